# graspsim_render: headless pictures and glTF scenes of grasps. It sees objects/ and robots/ only: the simulator
# or the pipeline fills a GraspScene (grasp_scene.hpp), so Bullet never reaches this library. OSMesa, libpng,
# libwebp and tinygltf are PRIVATE. libGL must never be linked as well: with -lGL ahead of OSMesa the image
# comes out black.
find_package(PNG REQUIRED)
find_package(TinyGLTF REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Animated WebP: WebPAnimEncoder (libwebpmux) and WebPAnimDecoder (libwebpdemux), Debian's libwebp-dev.
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp libwebpmux libwebpdemux)
add_library(graspsim_render
  image.cpp
  shading_mesh.cpp
  render_scene.cpp
  grasp_scene.cpp
  renderer.cpp
  gltf_export.cpp
  animation.cpp
)
add_library(graspsim::render ALIAS graspsim_render)
target_include_directories(graspsim_render PUBLIC ${GRASPSIM_INCLUDE_ROOT})
target_link_libraries(graspsim_render
  PUBLIC graspsim_objects graspsim_robots Eigen3::Eigen
  PRIVATE graspsim_warnings PkgConfig::OSMESA PkgConfig::WEBP PNG::PNG TinyGLTF::TinyGLTF)
