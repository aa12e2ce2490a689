find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(rockdem_test_main OBJECT main.cpp)
target_link_libraries(rockdem_test_main PUBLIC Catch2::Catch2)
# The test binaries run the engine in process too: they find the data folder as the build tree's rockdem does.
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${ROCKDEM_BUILD_TREE_MARKER} CONTENT "${CMAKE_SOURCE_DIR}\n")

# One executable per folder; every TEST_CASE becomes its own CTest test, labelled by its folder. Cases tagged
# [slow] (over ~20 s, or a whole suite) are also labelled slow: `ctest -LE slow` skips them.
foreach(group unit verification scenarios faults)
  file(GLOB sources CONFIGURE_DEPENDS ${group}/*.cpp)
  add_executable(test_${group} ${sources} $<TARGET_OBJECTS:rockdem_test_main>)
  target_link_libraries(test_${group} PRIVATE rockdem_app Catch2::Catch2)
  target_include_directories(test_${group} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${group} PRIVATE
    ROCKDEM_BINARY="$<TARGET_FILE:rockdem>"
    ROCKDEM_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_${group} rockdem)
  catch_discover_tests(test_${group} TEST_SPEC "~[slow]" TEST_PREFIX "${group}: " PROPERTIES LABELS ${group} ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
  catch_discover_tests(test_${group} TEST_SPEC "[slow]" TEST_PREFIX "${group}: " PROPERTIES LABELS slow ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endforeach()

# The structure: includes point down the layers, and the law concepts name a missing member.
add_test(NAME "structure: every include points down a layer, no source over 500 lines"
         COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/structure/layers.cmake)
# Only the headers' usage requirements, not rockdem_core itself, so that building them never rebuilds the library.
foreach(target compile_fail_law compile_fail_law_complete)
  add_library(${target} OBJECT EXCLUDE_FROM_ALL compile_fail/law_missing_member.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(${target} PRIVATE Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
endforeach()
target_compile_definitions(compile_fail_law_complete PRIVATE LAW_COMPLETE)
add_test(NAME "structure: a contact law without strain_energy fails to build, and the error names it"
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_law)
set_tests_properties("structure: a contact law without strain_energy fails to build, and the error names it"
                     PROPERTIES PASS_REGULAR_EXPRESSION "required expression [^ ]*L::strain_energy" LABELS structure)
add_test(NAME "structure: the same law with strain_energy builds"
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_law_complete)
# Every relative link of every tracked Markdown file names a file or folder that exists, and an anchor a heading
# of the page it points into (the installed documentation is checked the same way by install/installed_run.sh).
add_test(NAME "structure: every relative link in the Markdown files resolves, anchors included"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/structure/markdown_links.py ${CMAKE_SOURCE_DIR})
set_tests_properties("structure: every include points down a layer, no source over 500 lines"
                     "structure: the same law with strain_energy builds"
                     "structure: every relative link in the Markdown files resolves, anchors included" PROPERTIES LABELS structure)

# Fuzz targets (clang's libFuzzer): configure with clang and -DROCKDEM_FUZZ=ON; .ci/sanitize runs them.
if(ROCKDEM_FUZZ)
  foreach(front yaml lua)
    add_executable(fuzz_${front} fuzz/fuzz_scenario.cpp)
    target_link_libraries(fuzz_${front} PRIVATE rockdem_app)
    target_compile_options(fuzz_${front} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${front} PRIVATE -fsanitize=fuzzer)
  endforeach()
  target_compile_definitions(fuzz_lua PRIVATE ROCKDEM_FUZZ_LUA)
endif()

# The tutorial (scenarios/tutorial/README.md): every command as printed, in a folder laid out like the repository's top.
add_test(NAME "scenarios: every command of the tutorial runs as printed"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tutorial/run_tutorial.sh ${CMAKE_SOURCE_DIR} $<TARGET_FILE:rockdem>)
set_tests_properties("scenarios: every command of the tutorial runs as printed" PROPERTIES LABELS scenarios)

# The run folder read from Python (Debian's python3-meshio, -h5py, -pandas, -matplotlib under /usr/bin/python3):
# one small bonded uniaxial run with the xdmf recorder, then its series through meshio against run.h5, and the
# Python example of the run folder's page (framework/RUN_FOLDER.md) on it, with that page's HDF5 layout.
set(python_run ${CMAKE_CURRENT_BINARY_DIR}/python_xdmf_run)
add_test(NAME "python: the small bonded uniaxial run with the xdmf recorder"
         COMMAND $<TARGET_FILE:rockdem> run ${CMAKE_CURRENT_SOURCE_DIR}/python/xdmf_uniaxial.yaml --quiet --out ${python_run})
set_tests_properties("python: the small bonded uniaxial run with the xdmf recorder" PROPERTIES FIXTURES_SETUP python_run)
add_test(NAME "python: meshio reads the xdmf series, equal to run.h5 and series.csv"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_xdmf.py ${python_run})
add_test(NAME "python: framework/RUN_FOLDER.md's example draws its figure, and its HDF5 layout is the files'"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_readme.py ${CMAKE_SOURCE_DIR}/framework/RUN_FOLDER.md ${python_run})
set_tests_properties("python: meshio reads the xdmf series, equal to run.h5 and series.csv"
                     "python: framework/RUN_FOLDER.md's example draws its figure, and its HDF5 layout is the files'"
                     PROPERTIES FIXTURES_REQUIRED python_run)
set_tests_properties("python: the small bonded uniaxial run with the xdmf recorder"
                     "python: meshio reads the xdmf series, equal to run.h5 and series.csv"
                     "python: framework/RUN_FOLDER.md's example draws its figure, and its HDF5 layout is the files'"
                     PROPERTIES LABELS python)
# A small clump run with the xdmf recorder: its frames through meshio (clump field, rigid members) against run.h5.
set(python_clump_run ${CMAKE_CURRENT_BINARY_DIR}/python_xdmf_clump_run)
add_test(NAME "python: a small clump run with the xdmf recorder"
         COMMAND $<TARGET_FILE:rockdem> run ${CMAKE_CURRENT_SOURCE_DIR}/python/xdmf_clumps.yaml --quiet --out ${python_clump_run})
add_test(NAME "python: meshio reads a clump run's xdmf series, every disc with its clump, members rigid"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_xdmf_clumps.py ${python_clump_run})
set_tests_properties("python: a small clump run with the xdmf recorder" PROPERTIES FIXTURES_SETUP python_clump_run LABELS python)
set_tests_properties("python: meshio reads a clump run's xdmf series, every disc with its clump, members rigid"
                     PROPERTIES FIXTURES_REQUIRED python_clump_run LABELS python)
# The installed program, run away from the source tree, and the Debian package (tests/install/).
add_test(NAME "install: cmake --install into a moved prefix runs the main job from another folder"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/installed_run.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
add_test(NAME "install: cpack -G DEB builds a package with bin/rockdem, its data and its Depends"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_package.sh ${CMAKE_BINARY_DIR})
set_tests_properties("install: cmake --install into a moved prefix runs the main job from another folder"
                     PROPERTIES LABELS install)
set_tests_properties("install: cpack -G DEB builds a package with bin/rockdem, its data and its Depends"
                     PROPERTIES LABELS "install;slow")
# The structure tests build in the build tree: not while it is being packaged or installed from.
set_tests_properties("install: cpack -G DEB builds a package with bin/rockdem, its data and its Depends"
                     "install: cmake --install into a moved prefix runs the main job from another folder"
                     "structure: a contact law without strain_energy fails to build, and the error names it"
                     "structure: the same law with strain_energy builds" PROPERTIES RESOURCE_LOCK build_tree)
