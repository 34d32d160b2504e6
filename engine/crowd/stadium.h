// A procedural stadium: an oval bowl of stepped seat rows around the origin (+Y up), as a static
// mesh in the engine's Character form (one rigid node), plus where seats are: the crowd is placed
// by casting rays down onto the stands (crowd/placement.h), so a user's own stadium mesh works
// the same way.
#pragma once

#include <cstdint>

#include "asset/character.h"
#include "core/result.h"

namespace vantage {

struct StadiumOptions {
  std::uint32_t rows = 40;
  float innerRadiusX = 30.0f, innerRadiusZ = 20.0f;  // the first row's oval
  float rowDepth = 1.0f;   // tread depth (metres)
  float rowRise = 0.5f;    // riser height
  float seatWidth = 0.8f;  // spacing along a row
  // Around the oval. 64 keeps the chords within 8 cm of the oval at 70 m (20 cm at 170 m) and
  // halves the stands' triangles of 128 (-1.5 to -2 ms a frame on lavapipe, whose vertex stage
  // runs on one thread).
  std::uint32_t segments = 64;
};

// The stands' geometry limits: validateStadium's, and the scene format's for the crowd.* keys
// that shape the stands (docs/scene.schema.json states the same). Open intervals except
// rowRise's lower end.
struct StadiumLimits {
  float innerRadiusMin = 1.0f, innerRadiusMax = 1e4f;
  float rowDepthMin = 0.1f, rowDepthMax = 100.0f;
  float rowRiseMin = 0.0f, rowRiseMax = 100.0f;  // [min, max)
  float seatWidthMin = 0.1f, seatWidthMax = 100.0f;
};
inline constexpr StadiumLimits kStadiumLimits{};

// Errors name the option as "stadium.NAME: must be in (MIN, MAX)".
Status validateStadium(const StadiumOptions& options);

// The stands as a Character: one node, one rigid palette entry, concrete-grey rows and a pitch
// in mown stripes inside the first row (addPitch), triangles counter-clockwise seen from
// above/inside. Precondition: validateStadium succeeded.
Character buildStadium(const StadiumOptions& options);

// The same stands as drawn: each run of up to 8 rows one slope through its steps' front edges,
// whose fragment shader finds the tread or riser each pixel shows (Material::reliefRise; the
// last row's tread a flat strip), and the pitch. The stepped stands take a fragment for every
// tread and riser a 4x4 block of pixels touches; the slopes about one (docs/perf/journal.md).
// Seats are found on buildStadium's steps: the slope lies in front of the treads.
Character buildStadiumRelief(const StadiumOptions& options);

// Appends the pitch: the oval of radii rx, rz at y = 0 in mown stripes (two primitives, two
// materials). `c` has its node and palette entry.
void addPitch(Character& c, float rx, float rz);
// A round patch of that grass alone (a stage for one character).
Character buildGround(float radius);

// Seat candidates: (x, z) on each row's centre line, `seatWidth` apart, and the direction the
// seat faces (toward the pitch). Rays cast down through them find the seat surfaces.
struct SeatCandidate {
  float x, z;
  float yaw;  // rotation about +Y that turns +Z (a character's front) toward the pitch
};
std::vector<SeatCandidate> seatCandidates(const StadiumOptions& options);

}  // namespace vantage
