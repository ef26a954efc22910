# Pictures: the animation page, the SVG figures, the progress bar, and the page in a real browser.
add_aatsipp_test(test_render SOURCES test_Render.cpp
  LIBS ompl_aatsipp::render ompl_aatsipp::io nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
add_aatsipp_test(test_progress_bar SOURCES test_ProgressBar.cpp LIBS ompl_aatsipp::render)

# Headless Chromium; screenshots and the pages land in the artifact folder.
set(OMPL_AATSIPP_RENDER_ARTIFACTS "${CMAKE_BINARY_DIR}/test-artifacts/render")
add_aatsipp_test(test_render_browser SOURCES test_RenderBrowser.cpp LIBS ompl_aatsipp::render ompl_aatsipp::io)
target_compile_definitions(test_render_browser PRIVATE OMPL_AATSIPP_ARTIFACT_DIR="${OMPL_AATSIPP_RENDER_ARTIFACTS}")
