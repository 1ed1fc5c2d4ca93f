cmake_minimum_required(VERSION 3.22)
project(ankle_prestrain VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Debian's Simbody 3.7 headers hold classes whose layout changes with NDEBUG, and the
# library was built without it: defining NDEBUG crashes in State. Eigen's own checks are
# switched off by their own macro instead.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DEIGEN_NO_DEBUG")

option(ANKLE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ANKLE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# The Python module (python/) loads into an uninstrumented interpreter: not with sanitizers.
if(ANKLE_SANITIZE OR ANKLE_FUZZ)
  set(ANKLE_PYTHON_DEFAULT OFF)
else()
  set(ANKLE_PYTHON_DEFAULT ON)
endif()
option(ANKLE_PYTHON "Build the Python module ankle_prestrain (pybind11)" ${ANKLE_PYTHON_DEFAULT})
# The libraries also go into the Python extension module: position-independent code.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(ANKLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer: every target is compiled with coverage and ASan+UBSan; the fuzzers in
# tests/fuzz link libFuzzer's main. Build only them (.ci/fuzz): they need no Simbody.
if(ANKLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ANKLE_FUZZ needs clang and libFuzzer (./install-deps.sh --fuzz); configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian 12 packages only (install-deps.sh installs them).
find_package(Simbody REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# Debian's python3 has python3-numpy, -pytest, -pandas (install-deps.sh); an interpreter
# earlier on PATH (pyenv, conda) may lack them. -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter for the module and the tests")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_compile_options(-Wall -Wextra)
# Warnings are errors in CI (CI=true in its environment: the default of ANKLE_WERROR).
if("$ENV{CI}" STREQUAL "true")
  set(ankle_werror_default ON)
else()
  set(ankle_werror_default OFF)
endif()
option(ANKLE_WERROR "Treat compiler warnings as errors" ${ankle_werror_default})
if(ANKLE_WERROR)
  add_compile_options(-Werror)
  # GCC 12's -Wmaybe-uninitialized reports false positives inside libstdc++ (std::regex,
  # std::function) once the sanitizers instrument the code; it stays a warning there.
  if(ANKLE_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-error=maybe-uninitialized)
  endif()
endif()

add_subdirectory(description)
add_subdirectory(model)
add_subdirectory(xml)
add_subdirectory(app)
if(ANKLE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(validation)
  add_subdirectory(tests)
endif()
if(ANKLE_PYTHON)
  add_subdirectory(python)
endif()

# `cmake --install`: the program, the libraries with their headers, the CMake package
# ankle_prestrainConfig.cmake, the Python module and the reference models.
include(cmake/install_package.cmake)
