cmake_minimum_required(VERSION 3.22)
# C is enabled because CMake's FindHDF5 probes the HDF5 C compiler wrapper.
project(rockdem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The contact loop is the whole cost of a run; tuning for the build machine is worth it because
# rockdem is built where it runs (the README's quick start and CI both build from source).
option(ROCKDEM_NATIVE "Tune for the build machine (-march=native)" ON)
option(ROCKDEM_TESTS "Build the Catch2 test suite" ON)
# Sanitizers for the whole build and libFuzzer targets of the front ends (.ci/sanitize builds both, with clang).
set(ROCKDEM_SANITIZE "" CACHE STRING "sanitizers to build with, e.g. address,undefined")
option(ROCKDEM_FUZZ "Build the libFuzzer targets of the scenario front ends (clang)" OFF)
if(ROCKDEM_SANITIZE)
  add_compile_options(-fsanitize=${ROCKDEM_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${ROCKDEM_SANITIZE})
endif()
if(ROCKDEM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# No fused multiply-add contraction: the serial and the threaded contact loops must round identically.
# Aggregates initialised in part, the rest from their default member initialisers (svg::Chart), are meant.
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -ffp-contract=off)
if(ROCKDEM_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
find_package(CLI11 2 REQUIRED CONFIG)  # the command line (Debian libcli11-dev)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
# NLopt (Debian's libnlopt-cxx-dev): the derivative-free algorithms of `rockdem calibrate`.
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

# The engine, the laws and the components: one library (the registry's Catalog calls each folder's register
# function, so they link together); the layers are kept by what each folder includes (tests/layers.cmake).
file(GLOB ROCKDEM_LIB_SOURCES CONFIGURE_DEPENDS
  framework/*.cpp contact_laws/*.cpp components/*.cpp components/*/*.cpp)
add_library(rockdem_core STATIC ${ROCKDEM_LIB_SOURCES})
target_include_directories(rockdem_core PUBLIC ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(rockdem_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES}
  Threads::Threads OpenMP::OpenMP_CXX PkgConfig::LUA)
target_compile_definitions(rockdem_core PUBLIC ROCKDEM_VERSION="${PROJECT_VERSION}")

# Where the program finds scenarios/ and lua/ (framework/locations.cpp): installed, the share folder at this
# path from the binary's folder; in the build tree, the source folder named in a file beside the binaries.
include(GNUInstallDirs)
set(ROCKDEM_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/rockdem)
file(RELATIVE_PATH ROCKDEM_DATA_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/rockdem)
set(ROCKDEM_BUILD_TREE_MARKER rockdem-data-dir)
set_source_files_properties(framework/locations.cpp PROPERTIES COMPILE_DEFINITIONS
  "ROCKDEM_DATA_FROM_BINDIR=\"${ROCKDEM_DATA_FROM_BINDIR}\";ROCKDEM_BUILD_TREE_MARKER=\"${ROCKDEM_BUILD_TREE_MARKER}\"")

# The application: commands, suites, comparisons, the contact test (tests link it too), and main.
file(GLOB ROCKDEM_APP_SOURCES CONFIGURE_DEPENDS framework/cli/*.cpp)
list(REMOVE_ITEM ROCKDEM_APP_SOURCES ${CMAKE_SOURCE_DIR}/framework/cli/main.cpp)
add_library(rockdem_app STATIC ${ROCKDEM_APP_SOURCES})
target_link_libraries(rockdem_app PUBLIC rockdem_core PkgConfig::NLOPT CLI11::CLI11)
add_executable(rockdem framework/cli/main.cpp)
target_link_libraries(rockdem PRIVATE rockdem_app)
file(GENERATE OUTPUT $<TARGET_FILE_DIR:rockdem>/${ROCKDEM_BUILD_TREE_MARKER} CONTENT "${CMAKE_SOURCE_DIR}\n")

# `cmake --install build [--prefix P]`: the program, what it reads at run time, and the documentation.
install(TARGETS rockdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The folder pages of scenarios/ and lua/ are documentation: they go with the other pages, below, where the
# links between them resolve, and not into the data folder, where their links to the other pages would not.
install(DIRECTORY scenarios lua DESTINATION ${ROCKDEM_DATA_INSTALL_DIR}
        REGEX "/(scenarios/[a-z_]+|lua)/README\\.md$" EXCLUDE)
# The README and every page it leads to (and the picture it shows), each at its path relative to the README, so
# that every relative link resolves in PREFIX/share/doc/rockdem as in the source tree (install/installed_run.sh
# checks it there with tests/structure/markdown_links.py). A new page linked from these joins the list.
foreach(doc README.md framework/README.md framework/RUN_FOLDER.md framework/cli/README.md
            contact_laws/README.md contact_laws/PARAMETERS.md
            components/README.md components/PARAMETERS.md components/analysis/CRACKS.md lua/README.md
            scenarios/ldb/README.md scenarios/ldb/measured/README.md scenarios/ldb/measured/clumps/README.md
            scenarios/ldb/measured/rigid_grains/README.md scenarios/ldb/measured/interaction_range/README.md
            scenarios/ldb/measured/settling/README.md
            scenarios/flaws/README.md scenarios/flaws/measured/double_flaw_60_places/README.md scenarios/tutorial/README.md scenarios/bench/README.md scenarios/bench/granular_10k/SOURCE.md
            tests/README.md tests/verification/README.md
            scenarios/flaws/measured/double_flaw_sweep/cracks_parallel_bond_75deg_seed2.svg
            scenarios/ldb/measured/routes_plane.md scenarios/ldb/measured/routes_plane.svg)
  get_filename_component(doc_dir ${doc} DIRECTORY)
  install(FILES ${doc} DESTINATION ${CMAKE_INSTALL_DOCDIR}/${doc_dir})
endforeach()

# `cpack -G DEB` in the build folder: a Debian package installing under /usr, its Depends read from the
# binary's shared libraries by dpkg-shlibdeps (dpkg-dev).
set(ROCKDEM_MAINTAINER "rockdem maintainers <maintainers@rockdem.invalid>" CACHE STRING "the Debian package's Maintainer")
set(CPACK_PACKAGE_NAME rockdem)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "2D distinct element (DEM) framework for rock and granular mechanics")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${ROCKDEM_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# cpack (and `make install`) must not rebuild first: the package test runs beside tests that run the binaries
# it would relink. Build, then package.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
include(CPack)

if(ROCKDEM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
