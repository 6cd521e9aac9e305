// "No more than a scene needs": the tessellation level a view needs at an image size, so that a
// scene at level kAutoLevel is drawn with the fewest triangles that still look like the surface.
#pragma once
#include "renderer/camera.h"
#include "renderer/scene.h"
#include "renderer/teapot.h"

namespace bumplab {

// "No more than a scene needs": how far, in pixels on screen, the triangles of `level` stray from
// the true surface: the largest distance between P at quad centres and edge midpoints and the
// triangles' point there, projected for this camera and image size, over points in view.
double chordErrorPixels(const BezierSurface& surface, int level, const OrbitCamera& camera, int width,
                        int height);
// The smallest level whose chord error is under boundPixels (half a pixel by default), at most
// maxLevel.
inline constexpr double kChordBoundPixels = 0.5;
int chooseLevel(const BezierSurface& surface, const OrbitCamera& camera, int width, int height,
                double boundPixels = kChordBoundPixels, int maxLevel = kMaxMeshLevel);

// The displaced surface carries the depth map's detail, which no chord bound on the smooth patch
// sees: it needs quads no wider than boundPixels on screen (REYES's micropolygons; the reference
// is supersampled, so half a pixel), but never more quads than the map has texels across a
// patch, where finer quads read the same texels again.
int chooseDisplacedLevel(const BezierSurface& surface, const OrbitCamera& camera, int width, int height,
                         int texelsPerPatch, double boundPixels = kChordBoundPixels);

}  // namespace bumplab
