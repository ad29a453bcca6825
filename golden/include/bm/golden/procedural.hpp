#pragma once
// Built-in height maps, so that every scene runs without an input file.
// Heights are in [0, 1]; all are deterministic functions of their arguments.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bm/golden/gradient_source.hpp"
#include "bm/golden/grid.hpp"

namespace bm::golden {

// Running-bond brickwork: 8 courses, 4 bricks per course, bevelled edges and
// recessed mortar. Tiles seamlessly when width and height are multiples of 8.
HeightMap bricks(int width, int height);

// Concentric sinusoidal ripples around the centre, 8 wavelengths across.
HeightMap ripples(int width, int height);

// Fractal value noise: 5 octaves of bilinearly interpolated lattice noise
// from an integer hash of (x, y, seed). Tiles when width and height are
// multiples of 64.
HeightMap noise(int width, int height, std::uint32_t seed);

// The same maps a row at a time (gradient_source.hpp), value for value;
// bricks(), ripples() and noise() are these rows, held whole.
std::unique_ptr<HeightRows> brick_rows(int width, int height);
std::unique_ptr<HeightRows> ripple_rows(int width, int height);
std::unique_ptr<HeightRows> noise_rows(int width, int height, std::uint32_t seed);

// "bricks", "ripples" or "noise" (seed 1); nullptr for any other name.
std::unique_ptr<HeightRows> builtin_height_rows(const std::string& name, int width, int height);
// "bricks", "ripples" or "noise" (seed 1); nullopt for any other name.
std::optional<HeightMap> builtin_height_map(const std::string& name, int width, int height);
std::vector<std::string> builtin_height_map_names();

}  // namespace bm::golden
