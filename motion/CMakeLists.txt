add_library(ms_motion STATIC
  math.cpp error.cpp file_io.cpp skeleton.cpp clip.cpp
  text_limits.cpp bvh_read.cpp bvh_write.cpp bvh_layout.cpp forward_kinematics.cpp joint_roles.cpp clip_ops.cpp mirror.cpp
  library_schema.cpp library.cpp gltf_write.cpp two_bone_ik.cpp foot_plant.cpp key_poses.cpp key_extract.cpp concat.cpp)
target_include_directories(ms_motion PUBLIC ${PROJECT_SOURCE_DIR})
# glTF export (gltf_write.cpp): Debian's tinygltf shared library.
find_package(TinyGLTF REQUIRED)
target_link_libraries(ms_motion PUBLIC Threads::Threads PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
