# GoogleTest unit and integration tests, registered with ctest.
include(GoogleTest)

function(graindamp_test name)
  add_executable(${name} ${name}.cc)
  graindamp_link(${name})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GRAINDAMP_EXECUTABLE="$<TARGET_FILE:graindamp>")
  add_dependencies(${name} graindamp)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

graindamp_test(test_hertz)
graindamp_test(test_restitution)
graindamp_test(test_friction)
graindamp_test(test_energy)
graindamp_test(test_neighbour_list)
graindamp_test(test_bad_input)
