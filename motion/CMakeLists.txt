add_library(ms_motion STATIC
  math.cpp error.cpp file_io.cpp skeleton.cpp clip.cpp
  text_limits.cpp bvh_read.cpp bvh_write.cpp bvh_layout.cpp forward_kinematics.cpp joint_roles.cpp clip_ops.cpp mirror.cpp
  library_schema.cpp library.cpp library_sqlite.cpp gltf_write.cpp two_bone_ik.cpp foot_plant.cpp key_poses.cpp
  key_extract.cpp key_edit.cpp key_fit.cpp concat.cpp)
target_include_directories(ms_motion PUBLIC ${PROJECT_SOURCE_DIR})
# glTF export (gltf_write.cpp): Debian's tinygltf shared library.
find_package(TinyGLTF REQUIRED)
target_link_libraries(ms_motion PUBLIC Threads::Threads PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
# The PostgreSQL store (postgresql:// --db) when libpq is found (Debian's libpq-dev).
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LIBPQ QUIET IMPORTED_TARGET libpq)
endif()
if(LIBPQ_FOUND)
  target_sources(ms_motion PRIVATE library_pg.cpp library_pg_conn.cpp library_pg_cache.cpp)
  target_link_libraries(ms_motion PRIVATE PkgConfig::LIBPQ)
  set(MS_HAVE_POSTGRESQL ON CACHE INTERNAL "libpq found: the PostgreSQL library store is built")
else()
  message(STATUS "libpq not found: motionsketch is built without the PostgreSQL library store")
  target_sources(ms_motion PRIVATE library_pg_none.cpp)
  set(MS_HAVE_POSTGRESQL OFF CACHE INTERNAL "libpq found: the PostgreSQL library store is built")
endif()
