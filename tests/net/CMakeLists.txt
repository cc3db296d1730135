# SPDX-License-Identifier: AGPL-3.0-or-later
# Remote reading against a real nginx on 127.0.0.1 (a CTest fixture started and stopped around
# the tests that need it), plus the command line against it.
set(SPLINEWAVE_NET_WORK ${CMAKE_BINARY_DIR}/test_output/nginx)
add_test(NAME net.nginx_start
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nginx_setup.sh $<TARGET_FILE:splinewave> ${SPLINEWAVE_SAMPLE_DATA_DIR}
                 ${SPLINEWAVE_NET_WORK})
add_test(NAME net.nginx_stop COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nginx_fixture.sh stop ${SPLINEWAVE_NET_WORK}/server)
set_tests_properties(net.nginx_start PROPERTIES FIXTURES_SETUP nginx TIMEOUT 120 RESOURCE_LOCK nginx_data)
set_tests_properties(net.nginx_stop PROPERTIES FIXTURES_CLEANUP nginx TIMEOUT 30)

file(GLOB SPLINEWAVE_NET_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(splinewave_net_tests ${SPLINEWAVE_NET_TESTS})
target_link_libraries(splinewave_net_tests PRIVATE splinewave_net GTest::gtest GTest::gtest_main)
target_include_directories(splinewave_net_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(splinewave_net_tests PRIVATE SPLINEWAVE_NET_WORK="${SPLINEWAVE_NET_WORK}")
gtest_discover_tests(splinewave_net_tests TEST_PREFIX net. DISCOVERY_TIMEOUT 60
                     PROPERTIES FIXTURES_REQUIRED nginx TIMEOUT 120 RESOURCE_LOCK nginx_data)

file(GLOB SPLINEWAVE_NET_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.sh)
foreach(script ${SPLINEWAVE_NET_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME net.${name} COMMAND bash ${script} $<TARGET_FILE:splinewave> ${SPLINEWAVE_NET_WORK})
  set_tests_properties(net.${name} PROPERTIES FIXTURES_REQUIRED nginx TIMEOUT 300 RESOURCE_LOCK nginx_data)
endforeach()
