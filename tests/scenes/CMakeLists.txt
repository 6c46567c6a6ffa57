# Every reference scenario (scenes/*.fall) runs under CTest and must hold all its expectations:
# `ukemi run SCENE --quiet --out <build>/scene-results/<name>` exits 0. The glob is re-checked
# at build time (CONFIGURE_DEPENDS), so a new scene gets its test on the next build.
if(NOT TARGET ukemi)
  return()
endif()
file(GLOB _ukemi_scenes CONFIGURE_DEPENDS ${UKEMI_SOURCE_DIR}/scenes/*.fall)
list(SORT _ukemi_scenes)
foreach(_scene ${_ukemi_scenes})
  get_filename_component(_name ${_scene} NAME_WE)
  add_test(NAME scene.${_name}
    COMMAND $<TARGET_FILE:ukemi> run ${_scene} --quiet
            --out ${CMAKE_BINARY_DIR}/scene-results/${_name}
    WORKING_DIRECTORY ${UKEMI_SOURCE_DIR})
  set_tests_properties(scene.${_name} PROPERTIES TIMEOUT 300 LABELS scene)
  # Its twin without a controller (`--strategy none`, servos holding the posture): the baseline
  # the controller's figures are compared with; expectations written `for stiff` do not apply.
  file(READ ${_scene} _text)
  if(NOT _text MATCHES "\ncontroller none")
    add_test(NAME scene.${_name}.none
      COMMAND $<TARGET_FILE:ukemi> run ${_scene} --quiet --strategy none
              --out ${CMAKE_BINARY_DIR}/scene-results/${_name}.none
      WORKING_DIRECTORY ${UKEMI_SOURCE_DIR})
    set_tests_properties(scene.${_name}.none PROPERTIES TIMEOUT 300 LABELS scene)
  endif()
  # A scene with expectations written for a gain strategy also runs under it.
  foreach(_strategy oneshot zero adaptive adaptive_mpc)
    # The name whole: `for adaptive_mpc` does not ask for an `adaptive` run.
    if(_text MATCHES "\nexpect [^\n]* for ([a-z_]+, *)*${_strategy}(,|\n| )")
      add_test(NAME scene.${_name}.${_strategy}
        COMMAND $<TARGET_FILE:ukemi> run ${_scene} --quiet --strategy ${_strategy}
                --out ${CMAKE_BINARY_DIR}/scene-results/${_name}.${_strategy}
        WORKING_DIRECTORY ${UKEMI_SOURCE_DIR})
      set_tests_properties(scene.${_name}.${_strategy} PROPERTIES TIMEOUT 300 LABELS scene)
    endif()
  endforeach()
endforeach()
