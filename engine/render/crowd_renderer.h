// The GPU crowd pipeline: per frame, compute passes cull (one thread per instance:
// the frustum test, a list of the visible), map (one thread per visible character, dispatched
// indirectly: LOD, path mapping, the impostors' pose and quad, compaction into per-(archetype,
// LOD) draw lists, per-archetype lists of the point sprites that cast a shadow, and a list of the
// characters with a mesh), finalize (compacts non-empty draw records, sizes the blend dispatch),
// stencil + blend + hierarchy + palette (one thread per character with a mesh, dispatched
// indirectly), then one vkCmdDrawIndexedIndirectCount over the
// non-empty (archetype, LOD) records with vertex-shader skinning. Each pass runs over only the
// characters that need its work: lavapipe executes every statement for every 8 invocations,
// whichever branch their lanes take. CPU reference: crowd/reference.h and viewspace/evaluator.h.
//
// Resources: the frame uniforms exist per frame in flight (the CPU writes them); the GPU-written
// buffers (stencils, palettes, draw lists, records, counters) are single and ordered by a barrier
// at the start of each frame against the previous frame's reads, which costs nothing on lavapipe
// (it executes submissions in order) and keeps memory at one copy. Instance state (local camera,
// LOD) persists across frames: a culled character keeps its local camera.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "crowd/crowd.h"
#include "crowd/reference.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "render/character_renderer.h"
#include "vantage/gpu_types.h"

namespace vantage::render {

// Where crowd vertices are skinned. Measured on lavapipe in the same runs (docs/PERFORMANCE.md):
// compute ("skin once") wins at 1,000 characters, the vertex shader at 10,000 and beyond, where
// the extra pass costs more than the cheaper draw saves. The vertex shader is the default.
enum class CrowdSkinning { kVertexShader, kCompute };

struct CrowdRenderOptions {
  CrowdSkinning skinning = CrowdSkinning::kVertexShader;
  // Compute skinning's output, in vertices (32 bytes each); 0 = instances * 48, within
  // [65,536, 3,000,000]. Characters beyond it are not drawn (Readback::counters.visible.y tells).
  std::uint32_t maxSkinnedVertices = 0;
  // Draw the far level (LOD 2) as camera-facing impostors from a pose atlas rendered at start-up
  // (render/impostor_atlas.h): 2 triangles per character instead of a mesh.
  bool impostors = true;
  // Impostors at most this many pixels tall whose square lies wholly in view are drawn as one
  // point sprite each (one vertex instead of a quad's four and two triangles: on lavapipe quads
  // only cost a third more at 100,000 characters; up to 40 px rather than 24, 13 % less at 10,000).
  // The default takes every impostor of the default LOD thresholds. 0, or a device without large
  // points: quads only.
  float pointSpritePixels = 40.0f;
  // Of those, draw the ones narrower than the widest line as wide lines instead (a device with
  // wideLines): lavapipe rasterizes a line as one rectangle as tall as the character and only
  // as wide, where a point's square is as wide as it is tall (docs/PERFORMANCE.md).
  bool lineSprites = true;
  // And draw two neighbours (instances 2k, 2k + 1: seats side by side) that are both line
  // sprites side by side on screen as one line around both: a fifth fewer of the sprites' 4x4
  // blocks at 100,000 characters (docs/PERFORMANCE.md). Where they overlap, the split between
  // them cuts what reaches across (a far character's hand).
  bool pairSprites = true;
  // Impostors whose frame is smaller on screen than this (pixels: the side of its square) cast no
  // shadow: theirs falls a pixel or two beside them, mostly hidden by the row in front. On the
  // wave scene at 1280x720, 16 px changes 61-119 pixels of a 10,000-character frame (24 px:
  // thousands) and 0.1-0.6 % of a 100,000-character one (stand glimpsed between far characters),
  // for about 5 ms less CPU time a 100,000-character frame (docs/PERFORMANCE.md). 0: all cast.
  // SceneRenderer takes it from Lighting::shadowPixels (a scene's lights.sun.shadowPixels).
  float shadowPixels = 16.0f;
  // The sun's shadow map for each frame in flight (render/scene_renderer.h: one map for all), in
  // DEPTH_STENCIL_READ_ONLY_OPTIMAL when the colour pass samples it, with a depth-comparison
  // sampler. Empty: no shadows (nothing sampled, recordShadow unavailable).
  std::vector<VkImageView> shadowMaps;
  VkSampler shadowSampler = VK_NULL_HANDLE;
  // What the shadow pass's own sets hold at the shadow map's binding (never read; required with
  // shadow maps): any depth image in DEPTH_STENCIL_READ_ONLY_OPTIMAL other than the map being
  // drawn (binding that one makes llvmpipe recompile its shaders every frame).
  VkImageView shadowPassImage = VK_NULL_HANDLE;
};

// The sun's shadow map for one frame: the crowd is drawn into it from the light (recordShadow)
// and the colour pass samples it.
struct CrowdShadow {
  glm::mat4 viewProj{1.0f};  // world -> shadow map clip space (orthographic)
  glm::vec3 eye{0.0f};       // a point far back along the light: impostors face it
  float strength = 0.0f;     // 0: unshadowed
  float depthBias = 0.0f;    // in shadow-map depth units
  float normalOffset = 0.0f; // world units
  glm::vec2 mapSize{1.0f};   // the shadow map's width and height (pixels)
};

struct CrowdFrameSettings {
  bool cull = true;  // off: every instance is visible (tests of the evaluation passes)
  LodThresholds lod;
  Lighting lighting;
  CrowdShadow shadow;  // used when the renderer was given shadow maps
  // The viewer's controls: every archetype's r and weighting mode (barycentric only where the
  // view space has a hull), and colouring by LOD.
  std::optional<StencilOptions> stencil;
  bool lodColors = false;
  // Where recordDraw's viewport starts in the framebuffer (line sprites place their texels by
  // pixel position); its size is update's `viewport`.
  VkOffset2D viewportOffset{0, 0};
  // Write this frame's pass timestamps (passTimes). Not free on lavapipe: each timestamp flushes
  // what was recorded before it, and the one after the draws splits the colour pass in two
  // (about 1 ms of a 100,000-character frame; docs/PERFORMANCE.md): time a sample of frames.
  bool timePasses = false;
};

// Which of the crowd's draws a pass records (all by default).
struct CrowdParts {
  bool meshes = true, impostors = true;
};

class CrowdRenderer {
 public:
  // Whether this device can hold `crowd`: every storage buffer within maxStorageBufferRange, the
  // instances, palettes, draw lists and skinned vertices within maxTexelBufferElements (as
  // texels), skeletons within
  // VANTAGE_MAX_NODES, the impostor atlas within maxImageDimension2D. The constructor's
  // precondition; the error says what to reduce.
  static Status checkLimits(const gpu::Context& ctx, const Crowd& crowd,
                            const CrowdRenderOptions& options = {});

  // `crowd` must outlive the renderer.
  CrowdRenderer(gpu::Context& ctx, const Crowd& crowd, VkFormat colorFormat, VkFormat depthFormat,
                std::uint32_t framesInFlight, const CrowdRenderOptions& options = {});
  ~CrowdRenderer();
  CrowdRenderer(const CrowdRenderer&) = delete;
  CrowdRenderer& operator=(const CrowdRenderer&) = delete;

  std::uint32_t instanceCount() const { return instanceCount_; }
  std::uint32_t bucketCount() const { return bucketCount_; }
  std::uint32_t paletteStride() const { return paletteStride_; }
  CrowdSkinning skinning() const { return options_.skinning; }
  bool impostors() const { return atlas_ != nullptr; }
  std::uint32_t skinnedCapacity() const { return skinnedCapacity_; }

  // Writes slot's frame constants. The slot's previous submission must have retired.
  void update(std::uint32_t slot, const GlobalCamera& camera, VkExtent2D viewport,
              const CrowdFrameSettings& settings);
  // Records the compute passes (outside rendering).
  void recordCompute(VkCommandBuffer cb, std::uint32_t slot);
  // Records the draw (inside dynamic rendering with the formats given at construction).
  // `skinned` false draws the same records with a pass-through vertex shader: the raster
  // ceiling that `vantage bench` compares against (with compute skinning the draw already is
  // pass-through).
  // `parts` leaves meshes or impostors out (benchmarks measure what each costs).
  void recordDraw(VkCommandBuffer cb, std::uint32_t slot, bool skinned = true, CrowdParts parts = {});
  // Records the same records into the shadow map (inside depth-only dynamic rendering with
  // kDepthFormat), seen from the light: the skinned poses of the colour pass, impostors facing
  // the light and cut out by their alpha. After recordCompute; needs shadow maps.
  void recordShadow(VkCommandBuffer cb, std::uint32_t slot, CrowdParts parts = {});
  bool shadows() const { return !options_.shadowMaps.empty(); }
  // The far level's atlas (null without impostors).
  const struct ImpostorAtlas* impostorAtlas() const { return atlas_.get(); }

  // What the last frame computed, for tests and tools (submits copies and waits).
  struct Readback {
    gpu::CrowdCountersGpu counters;
    std::vector<gpu::InstanceStateGpu> states;   // per instance
    std::vector<gpu::StencilGpu> stencils;       // per visible slot
    std::vector<glm::mat4> palettes;             // per visible slot * paletteStride()
    std::vector<gpu::DrawCommandGpu> draws;      // the compacted mesh records (counters.drawCount.x)
    std::vector<gpu::DrawCommandGpu> impostorDraws;  // impostor records (drawCount.y)
    // Point-sprite impostor records (drawCount.z): VkDrawIndirectCommands in the first fields.
    std::vector<gpu::DrawCommandGpu> pointDraws;
    // The shadow pass's point-sprite records (drawCount.w): the casters among the sprites (points
    // and lines alike: the shadow pass draws them all as points).
    std::vector<gpu::DrawCommandGpu> shadowPointDraws;
    // Line-sprite records, class by class (FarSpriteClassGpu; VkDrawIndirectCommands, two
    // vertices per line: a character, or a pair of neighbours); empty without line sprites.
    std::vector<gpu::DrawCommandGpu> lineDraws;
    std::vector<gpu::CrowdSlotGpu> slots;        // per visible slot
    std::vector<gpu::CrowdSkinnedGpu> skinned;   // compute skinning's output (used part)
    std::vector<gpu::ImpostorQuadGpu> impostorQuads;  // per visible slot (impostor slots only)
  };
  Readback readBack();

  // GPU time per pass of the frame last recorded in `slot`, from timestamp queries (ms). Valid
  // once that frame has retired; false if it was not timed (CrowdFrameSettings::timePasses) or
  // without timestamp support.
  struct PassTimes {
    double cull = 0, finalize = 0, blend = 0, draw = 0;
  };
  bool passTimes(std::uint32_t slot, PassTimes* out) const;

  // Counts of the frame last recorded in `slot`, copied to host memory by that frame: visible
  // characters and characters per (archetype, LOD) bucket. Valid once that frame has retired.
  struct FrameCounts {
    std::uint32_t visible = 0;
    std::vector<std::uint32_t> perBucket;  // bucket = archetype * VANTAGE_MAX_LODS + lod
  };
  FrameCounts frameCounts(std::uint32_t slot);

  // Bytes of device memory the renderer allocated (buffers; the naive path's included).
  std::uint64_t memoryBytes() const;

  // The naive baseline of `vantage bench`: the CPU reference culls and evaluates every
  // character (crowd/reference.h, viewspace/evaluator.h), writes palettes into host memory, and
  // the frame issues one draw call per visible character at LOD 0. Returns the visible count.
  std::uint32_t recordNaive(VkCommandBuffer cb, std::uint32_t slot, const GlobalCamera& camera,
                            VkExtent2D viewport);

 private:
  void uploadStatic(const Crowd& crowd);
  void createPipelines(VkFormat colorFormat, VkFormat depthFormat);
  void createDescriptors(std::uint32_t framesInFlight);

  gpu::Context& ctx_;
  const Crowd& crowd_;  // must outlive the renderer
  CrowdRenderOptions options_;
  std::uint32_t skinnedCapacity_ = 0;
  struct LodMesh {
    std::uint32_t firstVertex, vertexCount, firstIndex, indexCount;
  };
  std::vector<LodMesh> lodMeshes_;  // per bucket
  std::uint32_t instanceCount_ = 0, bucketCount_ = 0, paletteStride_ = 1;
  std::vector<gpu::DrawCommandGpu> bucketTemplate_;
  // Static.
  gpu::Buffer archetypes_, keyViews_, stations_, hull_, waveSamples_, poses_, parents_, entries_,
      vertices_, indices_, instances_;
  // Written by the GPU.
  gpu::Buffer states_, stencils_, palettes_, buckets_, draws_, drawList_, counters_, slots_,
      blendList_, visibleList_, skinned_, bucketInfo_, impostorDraws_, pointDraws_, shadowPointDraws_,
      sprites_, spriteSlots_, farSprites_, lineDraws_, lineDrawCounts_,
      impostorInfo_, impostorRows_, impostorTiles_, impostorQuads_;
  gpu::Buffer quadIndices_;  // impostors: 4q + {0, 1, 2, 0, 2, 3} for every instance q
  std::unique_ptr<struct ImpostorAtlas> atlas_;
  VkSampler atlasSampler_ = VK_NULL_HANDLE;
  // Buffers read as texels of four floats or uints (culling and the map pass: archetypes_,
  // instances_, waveSamples_, impostorRows_; they and the blend pass: keyViews_, stations_; the
  // mesh draws: vertices_, instances_, drawList_ (two uints), palettes_, or after compute
  // skinning slots_ and skinned_; the impostors' vertex shaders: drawList_, impostorQuads_,
  // impostorTiles_, these two with an atlas only).
  struct {
    VkBufferView archetypes, archetypesUint, keyViews, keyViewsUint, stationsUint;
    VkBufferView instances, instancesUint, waveSamples, waveSamplesUint, impostorRows;
    VkBufferView drawList, quads, quadsUint, tiles;
    VkBufferView vertices, verticesUint, palettes;  // the mesh draws' (crowd.vert)
    VkBufferView slotsUint, skinned;                // after compute skinning (crowd_skinned.vert)
    VkBufferView statesUint, visibleUint, bucketInfoUint, impostorsUint;  // culling and the map pass
    // crowd_pair.comp's for the place pass; the map pass's sprites (FarSpriteGpu) for it and the
    // line sprites
    VkBufferView spriteSlots, farSprites;
  } texels_{};
  std::vector<gpu::Buffer> frames_;  // per frame in flight
  std::vector<gpu::Buffer> shadowFrames_;  // per frame in flight: the frame seen from the light
  std::vector<gpu::Buffer> countsReadback_;  // per frame in flight: counters + bucket records
  std::vector<gpu::Buffer> naivePalettes_, naiveDrawLists_;  // per frame in flight, host-written
  std::vector<VkDescriptorSet> naiveSets_;
  std::vector<VkBufferView> naiveTexels_;  // the naive sets' palettes and draw lists as texels
  VkQueryPool timestamps_ = VK_NULL_HANDLE;  // 5 per frame slot
  std::vector<bool> timePasses_;         // the slot's frame is timed (update's settings)
  std::vector<bool> timestampsWritten_;  // the slot's last frame wrote all five
  std::vector<bool> timestampsOpen_;     // reset by recordCompute, awaiting recordDraw's stamp
  double timestampPeriodNs_ = 0.0;
  float pointSpritePixels_ = 0.0f;  // options_.pointSpritePixels as the device allows
  std::uint32_t lineClasses_ = 0;   // line sprite classes (FarSpriteClassGpu) as the device allows
  std::uint32_t lineWidthExtra_ = 1;  // class c's lines c + this wide
  gpu::PipelineSet cull_, finalize_, blend_, draw_, skin_, drawSkinned_, impostor_;
  // With cull_'s layout and sets: the map pass and the sprites' pair and place passes.
  VkPipeline map_ = VK_NULL_HANDLE, pair_ = VK_NULL_HANDLE, place_ = VK_NULL_HANDLE;
  // draw_'s layout, unskinned vertex shader (vertex-shader skinning only: compute skinning's
  // draw is pass-through already). Each mode creates only its own pipelines.
  VkPipeline passThrough_ = VK_NULL_HANDLE;
  // Depth-only, into the shadow map: draw_'s, drawSkinned_'s and impostor_'s layouts.
  VkPipeline shadowDraw_ = VK_NULL_HANDLE, shadowSkinned_ = VK_NULL_HANDLE,
             shadowImpostor_ = VK_NULL_HANDLE, shadowImpostorPoints_ = VK_NULL_HANDLE;
  VkPipeline impostorPoints_ = VK_NULL_HANDLE;  // impostor_'s layout: far characters as points
  VkPipeline impostorLines_ = VK_NULL_HANDLE;   // and as lines (lineClasses_ != 0)
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  struct Sets {
    VkDescriptorSet cull, finalize, blend, draw, skin, drawSkinned, impostor;
    // The same graphics sets reading shadowFrames_ (allocated with shadow maps only).
    VkDescriptorSet shadowDraw, shadowSkinned, shadowImpostor;
  };
  std::vector<Sets> sets_;
  // The draw records with these pipelines and sets; the shadow pass's point records are the
  // casters' (shadowPointDraws_).
  void recordRecords(VkCommandBuffer cb, VkPipeline mesh, VkPipelineLayout meshLayout,
                     VkDescriptorSet meshSet, VkPipeline impostor, VkPipeline points,
                     VkDescriptorSet impostorSet, CrowdParts parts, bool shadowPass);
};

}  // namespace vantage::render
