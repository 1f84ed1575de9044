# Tests of the browser surface (web/, served by osc/'s OSCQuery server; docs/browser.md): the file route
# and the page layout as GoogleTest, and the page itself in Debian's headless Chromium driven by
# puppeteer-core (tests/web/package.json, pinned by package-lock.json; `make deps` runs npm ci here).
if(NOT TARGET versor_osc)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED CONFIG)
add_executable(web_tests web_files_test.cpp page_layout_test.cpp)
target_link_libraries(web_tests PRIVATE versor::osc GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(web_tests PRIVATE VERSOR_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
gtest_discover_tests(web_tests TEST_PREFIX web. DISCOVERY_TIMEOUT 60)

find_program(VERSOR_NODE node)
find_program(VERSOR_CHROMIUM chromium)
find_program(VERSOR_OSCSEND_WEB oscsend)
find_program(VERSOR_CURL_WEB curl)
if(VERSOR_NODE AND VERSOR_CHROMIUM AND VERSOR_OSCSEND_WEB AND VERSOR_CURL_WEB)
  add_test(NAME web.page COMMAND ${VERSOR_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/page.test.mjs $<TARGET_FILE:versor>
    ${CMAKE_CURRENT_SOURCE_DIR}/patches ${PROJECT_SOURCE_DIR}/tests/osc/patches/tone.toml)
  add_test(NAME web.load COMMAND ${VERSOR_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/load.test.mjs $<TARGET_FILE:versor>)
  # a Chromium each, and real time measured: not beside each other
  set_tests_properties(web.page web.load PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE
    ENVIRONMENT "VERSOR_CHROMIUM=${VERSOR_CHROMIUM}")
else()
  message(STATUS "web.page, web.load left out: they need node, chromium, oscsend and curl (make deps)")
endif()
