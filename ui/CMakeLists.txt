# ms_gui: the drawing application. ui/*.cpp are the panels and rendering
# (Dear ImGui, OpenGL); app/gui_*.cpp the window, input and entry point
# (GLFW, XInput2). Debian's libimgui-dev ships its GLFW and OpenGL3 backends
# as sources; they are compiled in from there, not copied.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
pkg_check_modules(XI REQUIRED IMPORTED_TARGET xi x11)
find_package(OpenGL REQUIRED)

set(MS_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends CACHE PATH "Dear ImGui backend sources")
file(GLOB MS_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB MS_APP_GUI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/gui_*.cpp)
list(FILTER MS_APP_GUI_SOURCES EXCLUDE REGEX "gui_unavailable\\.cpp$")

# The panels and rendering, without a window: unit tests link this.
add_library(ms_ui STATIC ${MS_UI_SOURCES})
target_include_directories(ms_ui PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ms_ui PUBLIC ms_motion ms_sketch PkgConfig::IMGUI PkgConfig::OPENEXR Threads::Threads)
foreach(m ms_recon ms_retrieval ms_refine ms_puppet ms_nl)
  if(TARGET ${m})
    target_link_libraries(ms_ui PUBLIC ${m})
  endif()
endforeach()

add_library(imgui_backends STATIC ${MS_IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${MS_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_include_directories(imgui_backends PUBLIC /usr/include/imgui/backends)
target_link_libraries(imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW3 OpenGL::GL ${CMAKE_DL_LIBS})
target_compile_options(imgui_backends PRIVATE -w)

add_library(ms_gui STATIC ${MS_APP_GUI_SOURCES})
target_link_libraries(ms_gui PUBLIC ms_ui ms_retrieval imgui_backends PkgConfig::GLFW3 PkgConfig::XI OpenGL::GL
                      CLI11::CLI11 nlohmann_json::nlohmann_json)
