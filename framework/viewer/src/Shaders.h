#pragma once
// GLSL 3.30 sources of the viewer's programs.

namespace dec::viewer::shaders {

// The mesh: lighting, flat or smooth normals, colormaps with optional isolines and a checkerboard
// in texture coordinates.
extern const char* const surfaceVertex;
extern const char* const surfaceFragment;

// The mesh's edges (wireframe) as one-pixel lines of one colour.
extern const char* const edgeVertex;
extern const char* const edgeFragment;

// Line segments widened to screen-space quads of a given pixel width by a geometry shader.
extern const char* const lineVertex;
extern const char* const lineGeometry;
extern const char* const lineFragment;

// Round markers (point sprites) with a darker rim.
extern const char* const markerVertex;
extern const char* const markerFragment;

// 2D overlay in pixel coordinates: filled rectangles and text from the font atlas.
extern const char* const overlayVertex;
extern const char* const overlayFragment;

}  // namespace dec::viewer::shaders
