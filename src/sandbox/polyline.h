// Polylines on the screen, made cheap to draw: Dear ImGui draws an anti-aliased line as six
// triangles a segment, and under llvmpipe a frame pays per triangle, so a path of many short,
// nearly collinear segments is drawn through the fewest points that look the same.
#pragma once

#include "math/arcball.h"  // Vec2

#include <vector>

namespace rotlab::sandbox {

// The points of `points` that keep its shape within `tolerancePixels` (Douglas–Peucker): the
// first and the last always, in order; every dropped point lies within the tolerance of the
// segment between the kept points around it. Fewer than three points come back as they are.
std::vector<Vec2> simplifiedPolyline(const std::vector<Vec2>& points, double tolerancePixels);

}  // namespace rotlab::sandbox
