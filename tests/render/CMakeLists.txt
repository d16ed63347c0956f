# The renderer (sim/render/): pixels, cameras, PNG files, glTF scenes.
find_package(TinyGLTF REQUIRED)  # the scenes are read back with the library that wrote them
graspsim_add_test(test_render_image SOURCES test_image.cpp LIBS graspsim_render)
graspsim_add_test(test_render_scene SOURCES test_render_scene.cpp LIBS graspsim_render)
graspsim_add_test(test_renderer SOURCES test_renderer.cpp LIBS graspsim_render)
graspsim_add_test(test_grasp_scene SOURCES test_grasp_scene.cpp LIBS graspsim_render)
graspsim_add_test(test_gltf_export SOURCES test_gltf_export.cpp LIBS graspsim_render TinyGLTF::TinyGLTF)
graspsim_add_test(test_shading_mesh SOURCES test_shading_mesh.cpp LIBS graspsim_render)
graspsim_add_test(test_animation SOURCES test_animation.cpp LIBS graspsim_render)
