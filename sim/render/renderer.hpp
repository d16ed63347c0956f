#pragma once
// Headless rendering of a RenderScene through OSMesa (Mesa's llvmpipe: no X server, no GPU).
//
// Each thread that renders owns one OpenGL 3.3 core-profile context (OSMesaCreateContextAttribs), created on its
// first snapshot (20-30 ms) and reused by every later one; meshes are uploaded once per thread and context and
// kept while their shared_ptr lives. Drawing: a directional light from over the camera's shoulder plus a fill
// light, Phong-like shading (smooth normals where the surface is smooth, the triangle's own normal across sharp
// edges), both faces lit, multisampled anti-aliasing (an MSAA framebuffer resolved into OSMesa's buffer), opaque
// items first and translucent ones back to front without depth writes. OSMesa fills its buffer on glFinish with
// rows bottom-up; the Image returned has rows top first. Deterministic: the same scene, camera and options give
// the same pixels (llvmpipe rasterises deterministically).
#include <string>

#include "sim/render/image.hpp"
#include "sim/render/render_scene.hpp"

namespace graspsim {

struct RenderOptions {
  int width = 640, height = 480;  // pixels, 1 to kMaxImageSide (checked before anything is drawn)
  int samples = 4;                // MSAA samples (clamped to what the driver offers; 1: none)
};

// Draws the scene as the camera sees it. Throws InputError for a bad image size (before any OpenGL call) and
// std::runtime_error when no OpenGL context can be made.
Image render(const RenderScene& scene, const Camera& camera, const RenderOptions& options = {});

// The OpenGL renderer and version of this thread's context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core
// Profile) Mesa 22.3.6" (creates the context when needed).
std::string renderer_info();

}  // namespace graspsim
