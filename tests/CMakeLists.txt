find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(rockdem_test_main OBJECT main.cpp)
target_link_libraries(rockdem_test_main PUBLIC Catch2::Catch2)

# One executable per folder; every TEST_CASE becomes its own CTest test, labelled by its folder. Cases tagged
# [slow] (over ~20 s, or a whole suite) are also labelled slow: `ctest -LE slow` skips them.
foreach(group unit verification scenarios)
  file(GLOB sources CONFIGURE_DEPENDS ${group}/*.cpp)
  add_executable(test_${group} ${sources} $<TARGET_OBJECTS:rockdem_test_main>)
  target_link_libraries(test_${group} PRIVATE rockdem_core Catch2::Catch2)
  target_include_directories(test_${group} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${group} PRIVATE
    ROCKDEM_BINARY="$<TARGET_FILE:rockdem>"
    ROCKDEM_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(test_${group} rockdem)
  catch_discover_tests(test_${group} TEST_SPEC "~[slow]" TEST_PREFIX "${group}: " PROPERTIES LABELS ${group})
  catch_discover_tests(test_${group} TEST_SPEC "[slow]" TEST_PREFIX "${group}: " PROPERTIES LABELS slow)
endforeach()
