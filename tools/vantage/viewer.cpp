#include "viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app.h"
#include "core/log.h"
#include "crowd/picking.h"
#include "crowd/reference.h"
#include "crowd/stadium.h"
#include "imgui_layer.h"
#include "render/scene_renderer.h"
#include "render/target.h"
#include "viewspace/stencil.h"

namespace vantage::cli {
namespace {

constexpr float kPi = 3.14159265f;
const char* const kWeightings[] = {"continuous", "barycentric", "inverse-distance"};

// World point -> pixel of the window's framebuffer.
struct Projector {
  glm::mat4 viewProj;
  glm::vec3 eye, forward;
  float width, height, focalPixels;  // focal length in pixels (vertical)

  Projector(const GlobalCamera& cam, VkExtent2D extent)
      : viewProj(cam.projection(float(extent.width) / float(std::max(extent.height, 1u))) * cam.view()),
        eye(cam.position),
        forward(glm::normalize(cam.lookAt - cam.position)),
        width(float(extent.width)),
        height(float(extent.height)),
        focalPixels(0.5f * float(extent.height) / std::tan(glm::radians(cam.fovYDegrees) * 0.5f)) {}

  bool operator()(const glm::vec3& p, ImVec2* out) const {
    const glm::vec4 clip = viewProj * glm::vec4(p, 1.0f);
    if (clip.w <= 1e-3f) return false;  // behind the camera
    *out = ImVec2((clip.x / clip.w * 0.5f + 0.5f) * width, (clip.y / clip.w * 0.5f + 0.5f) * height);
    return true;
  }
  float pixels(const glm::vec3& center, float radius) const {
    return radius * focalPixels / std::max(glm::dot(center - eye, forward), 1e-3f);
  }
};

ImU32 poseColor(std::uint32_t pose) {
  const float hue = std::fmod(0.618034f * float(pose), 1.0f);
  return ImColor::HSV(hue, 0.65f, 1.0f);
}

// A view space drawn in the scene, in the character's frame `placement`: its envelope (a
// sphere per look-at point and station distance), the key viewpoints (coloured by key pose), the
// local camera and its links to the stencil's key views (thickness by weight).
void drawViewSpace(ImDrawList* dl, const Projector& project, const ViewSpace& vs, const glm::mat4& placement,
                   const ViewCamera& local, const BlendStencil& stencil) {
  const float scale = glm::length(glm::vec3(placement[0]));
  auto world = [&](const glm::vec3& p) { return glm::vec3(placement * glm::vec4(p, 1.0f)); };
  auto stationPoint = [&](const KeyView& k, float distance) { return world(k.lookAt - k.direction * distance); };
  std::vector<std::pair<glm::vec3, float>> spheres;
  for (const KeyView& k : vs.keyViews())
    for (std::uint32_t s = 0; s < k.stationCount; ++s) {
      const float d = vs.stations()[k.firstStation + s].distance;
      bool seen = false;
      for (const auto& [c, r] : spheres) seen |= glm::length(c - k.lookAt) < 1e-3f && std::abs(r - d) < 1e-3f;
      if (!seen && spheres.size() < 32) spheres.push_back({k.lookAt, d});
    }
  for (const auto& [c, r] : spheres) {
    ImVec2 p;
    if (project(world(c), &p)) dl->AddCircle(p, project.pixels(world(c), r * scale), IM_COL32(120, 200, 255, 140), 64, 1.5f);
  }
  for (const KeyView& k : vs.keyViews())
    for (std::uint32_t s = 0; s < k.stationCount; ++s) {
      const Station& st = vs.stations()[k.firstStation + s];
      ImVec2 p;
      if (project(stationPoint(k, st.distance), &p)) dl->AddCircleFilled(p, 4.0f, poseColor(st.pose));
    }
  ImVec2 cam, look;
  const glm::vec3 camWorld = world(local.lookAt - local.direction * local.distance);
  // The local camera is the viewer's own (a view space seen through it): ring the stencil's
  // key viewpoints instead of linking them.
  const bool seen = project(camWorld, &cam);
  for (std::uint32_t i = 0; i < stencil.count; ++i) {
    const StencilEntry& e = stencil.entries[i];
    const KeyView& k = vs.keyViews()[e.view];
    float d = vs.stations()[k.firstStation + e.station].distance;
    if (e.station + 1 < k.stationCount) d += e.beta * (vs.stations()[k.firstStation + e.station + 1].distance - d);
    ImVec2 p;
    if (!project(stationPoint(k, d), &p)) continue;
    char label[32];
    std::snprintf(label, sizeof label, "%.2f", e.weight);
    if (seen) {
      dl->AddLine(cam, p, IM_COL32(255, 220, 60, 230), 1.0f + 5.0f * e.weight);
      dl->AddText(ImVec2(0.5f * (cam.x + p.x), 0.5f * (cam.y + p.y)), IM_COL32(255, 240, 160, 255), label);
    } else {
      dl->AddCircle(p, 6.0f + 14.0f * e.weight, IM_COL32(255, 220, 60, 230), 32, 2.5f);
      dl->AddText(ImVec2(p.x + 8.0f, p.y - 18.0f), IM_COL32(255, 240, 160, 255), label);
    }
  }
  if (!seen) return;
  if (project(world(local.lookAt), &look)) dl->AddLine(cam, look, IM_COL32(255, 255, 255, 160), 1.0f);
  dl->AddCircleFilled(cam, 7.0f, IM_COL32(255, 255, 255, 255));
  dl->AddCircle(cam, 7.0f, IM_COL32(0, 0, 0, 255), 16, 1.5f);
}

// The global camera's path drawn in the scene (the paper's Fig. 12b): its positions over the whole
// path, the camera now and the line to its look-at, the look-at ringed. Pieces behind the viewing
// camera are left out.
void drawGlobalPath(ImDrawList* dl, const Projector& project, const Scene& scene, float time) {
  const float start = scene.cameraPath.startTime(), end = scene.cameraPath.endTime();
  const int steps = std::clamp(int((end - start) * 20.0f), 2, 2000);
  ImVec2 previous;
  bool before = false;
  for (int i = 0; i <= steps; ++i) {
    ImVec2 p;
    const bool seen = project(scene.camera(start + (end - start) * float(i) / float(steps)).position, &p);
    if (seen && before) dl->AddLine(previous, p, IM_COL32(255, 120, 40, 220), 2.0f);
    previous = p;
    before = seen;
  }
  const GlobalCamera now = scene.camera(time);
  ImVec2 eye, look;
  const bool eyeSeen = project(now.position, &eye), lookSeen = project(now.lookAt, &look);
  if (eyeSeen && lookSeen) dl->AddLine(eye, look, IM_COL32(255, 255, 255, 160), 1.0f);
  if (lookSeen) dl->AddCircle(look, 8.0f, IM_COL32(255, 120, 40, 255), 24, 2.0f);
  if (eyeSeen) dl->AddCircleFilled(eye, 6.0f, IM_COL32(255, 120, 40, 255));
}

// The controls shared by both viewers: r and the weighting mode for every archetype, LOD
// colouring, shadows.
struct ViewControls {
  bool overrideStencil = false;
  int weighting = 0;
  int r = 3;
  bool lodColors = false;
  bool shadows = true;

  render::SceneFrameSettings settings() const {
    render::SceneFrameSettings s;
    if (overrideStencil) s.stencil = StencilOptions{std::uint32_t(r), WeightingMode(weighting)};
    s.lodColors = lodColors;
    s.shadows = shadows;
    return s;
  }
  // The options a CPU stencil of `a` uses under these controls (as the cull shader applies them).
  StencilOptions stencilFor(const Archetype& a) const {
    StencilOptions o = a.stencil;
    if (!overrideStencil) return o;
    o.r = std::uint32_t(r);
    if (WeightingMode(weighting) != WeightingMode::kBarycentric || a.viewSpace->isSingleViewSphere())
      o.mode = WeightingMode(weighting);
    return o;
  }
  void widgets(bool hasShadows) {
    ImGui::Checkbox("override r and weighting", &overrideStencil);
    if (overrideStencil) {
      ImGui::Combo("weighting", &weighting, kWeightings, 3);
      ImGui::SliderInt("r", &r, 1, int(kMaxStencilKeys));
    }
    ImGui::Checkbox("colour by LOD (green full, yellow simplified, red impostor)", &lodColors);
    if (hasShadows) ImGui::Checkbox("shadows", &shadows);
  }
};

void stencilTable(const ViewSpace& vs, const BlendStencil& stencil) {
  if (!ImGui::BeginTable("stencil", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) return;
  for (const char* h : {"key view", "station", "weight", "beta"}) ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  for (std::uint32_t i = 0; i < stencil.count; ++i) {
    const StencilEntry& e = stencil.entries[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(vs.keyViews()[e.view].id.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%u", e.station);
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", e.weight);
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", e.beta);
  }
  ImGui::EndTable();
}

// Frame-time statistics over the last frames, and the animation step: the wall clock, or a
// fixed 1/30 s in scripted runs (--frames), so that they are repeatable.
struct FrameClock {
  bool fixedStep = false;
  std::deque<float> ms;
  double last = glfwGetTime();
  float tick() {
    const double now = glfwGetTime();
    const float dt = float(now - last);
    last = now;
    ms.push_back(1e3f * dt);
    if (ms.size() > 60) ms.pop_front();
    return fixedStep ? 1.0f / 30.0f : std::min(dt, 0.1f);  // a stall does not jump the animation
  }
  float averageMs() const {
    float sum = 0.0f;
    for (float m : ms) sum += m;
    return ms.empty() ? 0.0f : sum / float(ms.size());
  }
};

// Cursor position in framebuffer pixels.
glm::vec2 cursorPixels(GLFWwindow* window, VkExtent2D extent) {
  double x, y;
  int w, h;
  glfwGetCursorPos(window, &x, &y);
  glfwGetWindowSize(window, &w, &h);
  return {float(x) * float(extent.width) / float(std::max(w, 1)), float(y) * float(extent.height) / float(std::max(h, 1))};
}

// What a viewer decides each frame, in its UI callback (after ImGui's NewFrame).
struct ViewFrame {
  GlobalCamera camera;
  render::SceneFrameSettings settings;
};
// The UI callback: the extent, the animation step, the counts of the frame this slot drew last,
// the average frame time.
using ViewUi = std::function<ViewFrame(VkExtent2D, float dt, const render::CrowdRenderer::FrameCounts&, float averageMs)>;

// The viewers' common loop: a swapchain, Dear ImGui over it, the scene renderer; `ui` builds
// the widgets and picks the camera, then the frame is drawn and the UI recorded on top.
int runViewer(gpu::Context& gpu, GLFWwindow* window, const Crowd& crowd, const Character* scenery,
              const render::SceneRenderOptions& renderOptions, const ViewerOptions& options, const ViewUi& ui) {
  if (auto st = render::SceneRenderer::checkLimits(gpu, crowd, scenery); !st) return inputError(st.error());
  auto swapchain = gpu::Swapchain::create(gpu, window);
  if (!swapchain) return inputError(swapchain.error());
  gpu::Swapchain& sc = **swapchain;
  ui::ImGuiLayer layer(gpu, window, sc.format(), sc.imageCount());
  gpu::FrameRing frames(gpu);
  render::SceneRenderer renderer(gpu, crowd, scenery, sc.format(), render::kDepthFormat, frames.size(), renderOptions);
  FrameClock clock;
  clock.fixedStep = options.maxFrames != 0;
  return windowLoop(gpu, window, sc, frames, options.maxFrames, options.resizeAt,
                    [&](gpu::FrameSlot& slot, VkExtent2D extent, float, const BeginRendering& begin) {
    const float dt = clock.tick();
    layer.newFrame();
    const ViewFrame f = ui(extent, dt, renderer.crowd().frameCounts(slot.index), clock.averageMs());
    renderer.update(slot.index, f.camera, extent, f.settings);
    renderer.recordBeforeRendering(slot.cmd, slot.index);
    begin(renderer.targetClear(slot.index, kBackground));
    renderer.recordDraw(slot.cmd, slot.index);
  }, options.screenshot, [&](VkCommandBuffer cb, VkImageView view, VkExtent2D extent, std::uint32_t generation) {
    layer.record(cb, view, extent, generation);
  });
}

}  // namespace

int viewScene(gpu::Context& gpu, GLFWwindow* window, const Scene& scene, const ViewerOptions& options) {

  ViewControls controls;
  bool playing = true, fly = false, globalPath = options.globalPath;
  float speed = 1.0f, time = scene.cameraPath.startTime(), flySpeed = 12.0f, lookDistance = 25.0f;
  glm::vec3 flyPosition{0.0f};
  float yaw = 0.0f, pitch = 0.0f;
  std::optional<std::uint32_t> picked;
  std::uint32_t frame = 0;
  glm::vec2 pressAt{-1.0f};
  glm::vec2 lastCursor{0.0f};
  auto flyForward = [&] {
    return glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw));
  };
  auto camera = [&] {
    if (!fly) return scene.camera(time);
    GlobalCamera c = scene.camera(time);  // the path's lens and animation time
    c.position = flyPosition;
    c.lookAt = flyPosition + flyForward() * lookDistance;
    return c;
  };
  auto pick = [&](const glm::vec2& pixel, VkExtent2D extent) {
    glm::vec3 o, d;
    const GlobalCamera cam = camera();
    pixelRay(cam, pixel.x, pixel.y, float(extent.width), float(extent.height), &o, &d);
    const auto hit = pickCharacter(scene.crowd, cam, o, d);
    picked = hit ? std::optional<std::uint32_t>(hit->instance) : std::nullopt;
    if (hit) VANTAGE_INFO("picked character %u (%.1f m away)", hit->instance, hit->distance);
    else VANTAGE_INFO("picked nothing at (%.0f, %.0f)", pixel.x, pixel.y);
  };

  const render::SceneRenderOptions ro = sceneRenderOptions(scene);
  return runViewer(gpu, window, scene.crowd, scene.hasStadium ? &scene.stadium : nullptr, ro, options,
                   [&](VkExtent2D extent, float dt, const render::CrowdRenderer::FrameCounts& counts, float averageMs) {
    const ImGuiIO& io = ImGui::GetIO();

    // Input the UI does not take: fly with WASD/QE and the right mouse; click to pick.
    const glm::vec2 cursor = cursorPixels(window, extent);
    if (fly && !io.WantCaptureKeyboard) {
      const glm::vec3 forward = flyForward();
      const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
      const float step = flySpeed * dt * (glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ? 4.0f : 1.0f);
      auto key = [&](int k) { return glfwGetKey(window, k) == GLFW_PRESS ? 1.0f : 0.0f; };
      flyPosition += step * (forward * (key(GLFW_KEY_W) - key(GLFW_KEY_S)) + right * (key(GLFW_KEY_D) - key(GLFW_KEY_A)) +
                             glm::vec3(0, 1, 0) * (key(GLFW_KEY_E) - key(GLFW_KEY_Q)));
    }
    if (fly && !io.WantCaptureMouse && glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS) {
      yaw += 0.005f * (cursor.x - lastCursor.x);
      pitch = std::clamp(pitch - 0.005f * (cursor.y - lastCursor.y), -1.5f, 1.5f);
    }
    lastCursor = cursor;
    const bool leftDown = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    if (leftDown && !io.WantCaptureMouse && pressAt.x < 0.0f) pressAt = cursor;
    if (!leftDown && pressAt.x >= 0.0f) {
      if (glm::length(cursor - pressAt) < 4.0f) pick(cursor, extent);  // a click, not a drag
      pressAt = glm::vec2(-1.0f);
    }
    if (options.click && frame == 2) pick(*options.click, extent);

    // The panel.
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::Begin("Vantage", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("%s", gpu.info().name.c_str());
    ImGui::Text("%.1f ms/frame (%.0f fps), %u x %u", averageMs, 1e3f / std::max(averageMs, 1e-3f), extent.width,
                extent.height);
    std::uint32_t perLod[VANTAGE_MAX_LODS] = {};
    for (std::size_t b = 0; b < counts.perBucket.size(); ++b) perLod[b % VANTAGE_MAX_LODS] += counts.perBucket[b];
    ImGui::Text("%zu characters, %u visible: %u full, %u simplified, %u impostors", scene.crowd.instances.size(),
                counts.visible, perLod[0], perLod[1], perLod[2]);
    ImGui::Separator();
    if (ImGui::Button(playing ? "pause" : "play")) playing = !playing;
    ImGui::SameLine();
    ImGui::SliderFloat("speed", &speed, 0.0f, 4.0f, "%.2fx");
    ImGui::SliderFloat("time", &time, scene.cameraPath.startTime(), scene.cameraPath.endTime(), "%.2f s");
    if (ImGui::Checkbox("fly the camera (WASD, QE, right mouse, shift)", &fly) && fly) {
      const GlobalCamera c = scene.camera(time);
      const glm::vec3 f = glm::normalize(c.lookAt - c.position);
      flyPosition = c.position;
      yaw = std::atan2(f.x, -f.z);
      pitch = std::asin(std::clamp(f.y, -1.0f, 1.0f));
      lookDistance = glm::length(c.lookAt - c.position);
    }
    if (fly) {
      ImGui::SliderFloat("fly speed", &flySpeed, 1.0f, 60.0f, "%.0f m/s");
      ImGui::SliderFloat("look-at distance", &lookDistance, 2.0f, 150.0f, "%.0f m");
    }
    ImGui::Checkbox("the global camera's path and look-at", &globalPath);
    ImGui::Separator();
    controls.widgets(scene.lighting.shadows);
    ImGui::Separator();
    const GlobalCamera cam = camera();
    if (globalPath) drawGlobalPath(ImGui::GetBackgroundDrawList(), Projector(cam, extent), scene, time);
    if (picked) {
      const Instance& in = scene.crowd.instances[*picked];
      const Archetype& a = scene.crowd.archetypes[in.archetype];
      const ViewCamera local = mapCamera(scene.crowd, in, cam);
      const BlendStencil stencil = computeStencil(*a.viewSpace, local, controls.stencilFor(a));
      ImGui::Text("character %u (archetype %u, %s mapping)", *picked, in.archetype,
                  in.mapping == MappingKind::kWave ? "wave" : "rigid");
      ImGui::Text("local camera: distance %.2f, time %.2f", local.distance, local.time);
      stencilTable(*a.viewSpace, stencil);
      if (ImGui::Button("clear selection")) picked.reset();
      else drawViewSpace(ImGui::GetBackgroundDrawList(), Projector(cam, extent), *a.viewSpace, placementMatrix(in), local, stencil);
    } else {
      ImGui::TextUnformatted("click a character to see its view space");
    }
    ImGui::End();

    if (playing) {
      time += speed * dt;
      if (time > scene.cameraPath.endTime()) time = scene.cameraPath.startTime();
    }
    ++frame;
    return ViewFrame{cam, controls.settings()};
  });
}

int viewViewSpace(gpu::Context& gpu, GLFWwindow* window, const LoadedViewSpace& loaded,
                  const ViewerOptions& options) {
  // One character at the origin whose local camera is the window's camera (the rigid mapping).
  auto archetype = makeArchetype(loaded.character, std::make_shared<const ViewSpace>(loaded.viewSpace), loaded.stencil);
  if (!archetype) return inputError(archetype.error());
  Crowd crowd;
  crowd.archetypes.push_back(std::move(archetype).value());
  crowd.instances.push_back(Instance{});
  const Archetype& a = crowd.archetypes[0];
  const ViewSpace& vs = *a.viewSpace;

  // The orbit starts in the first key view's direction, outside the envelope so that it and the
  // key viewpoints are in view (the stencil depends on the direction; distances beyond the last
  // station use the last one).
  const KeyView& first = vs.keyViews()[0];
  const glm::vec3 target = vs.defaultLookAt();
  float envelope = 0.0f;
  for (const Station& s : vs.stations()) envelope = std::max(envelope, s.distance);
  float distance = 1.6f * envelope;
  float yaw = std::atan2(-first.direction.x, first.direction.z);
  float pitch = std::min(std::asin(std::clamp(-first.direction.y, -1.0f, 1.0f)) + 0.3f, 1.4f);  // a little above
  float sampleTime = first.time;
  float minTime = first.time, maxTime = first.time;
  for (const KeyView& k : vs.keyViews()) minTime = std::min(minTime, k.time), maxTime = std::max(maxTime, k.time);
  ViewControls controls;
  bool showPath = true;
  std::vector<glm::vec3> path;
  glm::vec2 lastCursor{0.0f};
  auto camera = [&] {
    GlobalCamera c;
    c.position = target + distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    c.lookAt = target;
    c.nearPlane = 0.05f;
    c.fovYDegrees = 40.0f;
    c.time = sampleTime;
    return c;
  };

  // The character stands on a patch of grass, its shadow on it.
  const Character ground = buildGround(std::max(2.0f * envelope, 3.0f));
  return runViewer(gpu, window, crowd, &ground, render::SceneRenderOptions{}, options,
                   [&](VkExtent2D extent, float, const render::CrowdRenderer::FrameCounts&, float averageMs) {
    const ImGuiIO& io = ImGui::GetIO();
    // Dragging orbits the camera and traces its path; the wheel moves it in and out.
    const glm::vec2 cursor = cursorPixels(window, extent);
    float dragYaw = glm::radians(options.orbitDegreesPerFrame), dragPitch = 0.0f;
    if (!io.WantCaptureMouse && glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
      dragYaw -= 0.006f * (cursor.x - lastCursor.x);
      dragPitch += 0.006f * (cursor.y - lastCursor.y);
    }
    lastCursor = cursor;
    if (!io.WantCaptureMouse) distance = std::clamp(distance * std::pow(0.9f, io.MouseWheel), 0.2f, 500.0f);
    if (dragYaw != 0.0f || dragPitch != 0.0f) {
      yaw += dragYaw;
      pitch = std::clamp(pitch + dragPitch, -1.5f, 1.5f);
      // Traced on the envelope, where the key viewpoints are.
      const GlobalCamera c = camera();
      path.push_back(target + glm::normalize(c.position - target) * std::min(distance, envelope));
      if (path.size() > 4000) path.erase(path.begin());
    }
    const GlobalCamera cam = camera();
    const ViewCamera local = mapCamera(crowd, crowd.instances[0], cam);
    const BlendStencil stencil = computeStencil(vs, local, controls.stencilFor(a));

    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::Begin("View space", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("%zu key views, %zu key poses, %u samples", vs.keyViews().size(), vs.poses().size(), vs.sampleCount());
    ImGui::Text("%.1f ms/frame", averageMs);
    ImGui::TextUnformatted("drag: orbit (the pose follows), wheel: distance");
    ImGui::SliderFloat("distance", &distance, 0.2f, 100.0f, "%.2f");
    if (maxTime > minTime) ImGui::SliderFloat("sampling time", &sampleTime, minTime, maxTime, "%.2f s");
    ImGui::Checkbox("show the traced path", &showPath);
    ImGui::SameLine();
    if (ImGui::Button("clear path")) path.clear();
    controls.widgets(false);
    ImGui::Separator();
    ImGui::TextUnformatted("stencil");
    stencilTable(vs, stencil);
    ImGui::End();

    const Projector project(cam, extent);
    ImDrawList* dl = ImGui::GetBackgroundDrawList();
    drawViewSpace(dl, project, vs, glm::mat4(1.0f), local, stencil);
    if (showPath)
      for (std::size_t i = 1; i < path.size(); ++i) {
        ImVec2 p0, p1;
        if (project(path[i - 1], &p0) && project(path[i], &p1)) dl->AddLine(p0, p1, IM_COL32(255, 120, 60, 220), 2.0f);
      }

    return ViewFrame{cam, controls.settings()};
  });
}

}  // namespace vantage::cli
