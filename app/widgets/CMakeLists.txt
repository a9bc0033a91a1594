# pdk_gui_widgets: Qt6 widgets both GUIs share (schema-generated parameter forms, log view,
# translation loading). No VTK here: the 3D view is app/view.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets LinguistTools)

add_library(pdk_gui_widgets SHARED
  schema_form.cpp
  field_editor.cpp
  log_view.cpp
  translations.cpp
)
set_target_properties(pdk_gui_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(pdk_gui_widgets PUBLIC pdk_engine Qt6::Widgets)
target_compile_options(pdk_gui_widgets PRIVATE -Wall -Wextra)
set_target_properties(pdk_gui_widgets PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS pdk_gui_widgets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT gui)

# The .qm catalogues of translations/ are compiled with this library.
add_subdirectory(${PROJECT_SOURCE_DIR}/translations ${CMAKE_BINARY_DIR}/translations)

if(PDK_BUILD_TESTS)
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_executable(test_schema_form test/schema_form_test.cpp)
  set_target_properties(test_schema_form PROPERTIES AUTOMOC ON)
  target_link_libraries(test_schema_form PRIVATE pdk_gui_widgets Qt6::Test)
  # Every plugin of the tree must be built for the "renders every plugin" test.
  get_property(plugin_dirs DIRECTORY ${PROJECT_SOURCE_DIR}/plugins PROPERTY SUBDIRECTORIES)
  foreach(dir IN LISTS plugin_dirs)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(type STREQUAL "MODULE_LIBRARY")
        add_dependencies(test_schema_form ${target})
      endif()
    endforeach()
  endforeach()
  add_test(NAME test_schema_form COMMAND test_schema_form)
  set_tests_properties(test_schema_form PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endif()
