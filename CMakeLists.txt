cmake_minimum_required(VERSION 3.25)
project(motionsketch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(MS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MS_BUILD_GUI "Build the GUI (GLFW, OpenGL, Dear ImGui)" ON)
option(MS_BUILD_TESTS "Build the tests" ON)
option(MS_BUILD_BENCH "Build the benchmarks" ON)
option(MS_FUZZ "Build the libFuzzer targets (clang; implies sanitizers)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(MS_FUZZ)
  set(MS_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(MS_SANITIZE)
  # Eigen switches to its own aligned allocator under AddressSanitizer, which
  # frees with a layout that Debian's libceres (built without it) did not
  # allocate with; keep plain malloc, as the library does (x86-64 malloc is
  # 16-byte aligned).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Where the shared, read-only data lives (motion capture clips); tests skip
# with a message when it is absent.
set(MS_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the checkout")

find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_subdirectory(motion)
add_subdirectory(sketch)
foreach(m recon retrieval refine puppet nl)  # in dependency order
  if(EXISTS "${CMAKE_SOURCE_DIR}/${m}/CMakeLists.txt")
    add_subdirectory(${m})
  endif()
endforeach()
if(MS_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if((MS_BUILD_TESTS OR MS_BUILD_BENCH) AND TARGET ms_retrieval AND TARGET ms_refine)
  add_subdirectory(testsupport)
endif()

if(MS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
