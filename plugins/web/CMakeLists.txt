# pamor::web: the live web view's server (docs/web.md): HTTP for a fixed set of static files and a
# WebSocket that streams a Player and takes its commands, on Boost.Beast (header-only, compiled into
# this library so that users' own code never includes it).
find_package(Boost 1.70 QUIET CONFIG COMPONENTS headers)
if(NOT Boost_FOUND)
  pamor_skip_plugin(web "Boost 1.70+ headers (Beast, Asio) not found (apt-get install libboost-dev)")
  return()
endif()
find_package(Threads REQUIRED)

pamor_add_plugin(web
  SOURCES src/web_server.cpp
  DEPENDS Threads::Threads
  PACKAGE_DEPENDENCIES ${CMAKE_CURRENT_SOURCE_DIR}/pamor_webDependencies.cmake
  TESTS tests/test_command_json.cpp)
# Include directories only (not Boost::headers): the installed package then needs no Boost.
target_include_directories(pamor_web SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
# The page and its JavaScript (built from ui/, committed: the page works with no network).
install(DIRECTORY static/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pamor/web)

if(PAMOR_BUILD_TESTS)
  # The server against a hand-written HTTP / WebSocket client on raw sockets (no Beast on the test's
  # side), as one ctest test inside a private network namespace (scripts/netns.sh; exit 77: skipped).
  add_executable(test_web_server tests/test_web_server.cpp)
  target_link_libraries(test_web_server PRIVATE pamor::web GTest::gtest_main)
  target_compile_definitions(test_web_server PRIVATE PAMOR_WEB_STATIC_DIR="${CMAKE_CURRENT_SOURCE_DIR}/static"
                             PAMOR_G1_URDF_DIR="${PROJECT_SOURCE_DIR}/assets/g1/urdf")
  pamor_target_warnings(test_web_server)
  add_test(NAME test_web_server COMMAND sh ${PAMOR_NETNS} $<TARGET_FILE:test_web_server>)
  set_tests_properties(test_web_server PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS web)
endif()

if(PAMOR_BUILD_TESTS AND PAMOR_BUILD_TOOLS AND TARGET pamor_lcm)
  # The page in real headless Chromium against `pamor serve --http` (tests/view_test.sh; needs
  # Debian's chromium, Node.js and `npm ci` in ui/ for playwright-core, else skipped with the reason).
  # Chromium's software WebGL takes a core: PROCESSORS 2 keeps other tests off the machine meanwhile.
  add_test(NAME web_view_chromium
    COMMAND sh ${PAMOR_NETNS} sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/view_test.sh $<TARGET_FILE:pamor>
            ${PROJECT_SOURCE_DIR}/weights/pamor-small ${CMAKE_CURRENT_SOURCE_DIR}/ui ${CMAKE_CURRENT_BINARY_DIR}/view_test)
  set_tests_properties(web_view_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 PROCESSORS 2 LABELS web)
endif()

if(PAMOR_BUILD_TESTS AND PAMOR_BUILD_TOOLS)
  # The user-study page: study make, study serve, 5 scripted trials in headless Chromium, study score.
  add_test(NAME web_study_chromium
    COMMAND sh ${PAMOR_NETNS} sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/study_test.sh $<TARGET_FILE:pamor>
            ${PROJECT_SOURCE_DIR}/weights/pamor-small ${CMAKE_CURRENT_SOURCE_DIR}/ui ${CMAKE_CURRENT_BINARY_DIR}/study_test)
  set_tests_properties(web_study_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 PROCESSORS 2 LABELS web)
endif()
