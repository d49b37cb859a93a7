# rotlab_touch: the page's touch gestures (one finger drags, two pinch, a swipe changes tab),
# pure and tested natively. The page itself (web_main.cpp, web_shell.html) is built by the web
# build only (web.cmake).
add_library(rotlab_touch STATIC touch_gestures.cpp)
target_link_libraries(rotlab_touch PUBLIC rotlab_sandbox PRIVATE rotlab_warnings)
if(EMSCRIPTEN)
  include(web.cmake)
endif()
