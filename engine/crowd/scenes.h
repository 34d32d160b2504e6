// Synthetic crowd layouts for benchmarks and tests (the Mexican-wave scene file replaces these
// for demos): a stadium-like oval bowl of seat rows around the origin.
#pragma once

#include <cstdint>
#include <vector>

#include "crowd/crowd.h"

namespace vantage {

struct StadiumGridOptions {
  std::uint32_t characters = 1000;
  float innerRadiusX = 30.0f, innerRadiusZ = 20.0f;  // the oval of the first row
  float rowDepth = 1.0f;   // metres between rows
  float rowRise = 0.5f;    // metres each row rises
  float seatWidth = 0.8f;  // metres between neighbours in a row
  std::uint32_t seed = 1;  // tint and scale variety
  MappingKind mapping = MappingKind::kWave;
  float waveWidth = 1.2f;  // radians
  // Relative weight of each archetype (a mix in proportions); empty: all equal. Seats draw
  // their archetype at random (seeded) with these weights: no stripes of one colour.
  std::vector<std::uint32_t> archetypeWeights;
};

// Fills crowd.instances (archetypes must be set): rows of seats facing the centre, archetypes
// drawn by archetypeWeights, tint and scale varied, the wave centre at the origin.
void fillStadiumGrid(Crowd& crowd, const StadiumGridOptions& options);

// A global camera for runtime t: circles the bowl and looks at the rows across the pitch.
GlobalCamera stadiumCamera(const StadiumGridOptions& options, float t);

}  // namespace vantage
