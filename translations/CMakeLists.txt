# Qt Linguist catalogues of the GUIs: pdk_en.ts is the source language, pdk_de.ts and pdk_es.ts
# are German and Spanish. The build compiles them to .qm files in bin/translations (found next to
# the executables); installed they go to share/pickingdk/translations.
# `ninja pdk_update_translations` re-scans the GUI sources with lupdate (keeps translations).
set(pdk_ts_files
  ${CMAKE_CURRENT_SOURCE_DIR}/pdk_en.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/pdk_de.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/pdk_es.ts)
set(pdk_qm_dir ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/translations)
set_source_files_properties(${pdk_ts_files} PROPERTIES OUTPUT_LOCATION ${pdk_qm_dir})
qt6_add_lrelease(pdk_gui_widgets TS_FILES ${pdk_ts_files} QM_FILES_OUTPUT_VARIABLE pdk_qm_files)
install(FILES ${pdk_qm_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/pickingdk/translations
        COMPONENT gui)

set(pdk_gui_source_dirs
  ${PROJECT_SOURCE_DIR}/app/widgets ${PROJECT_SOURCE_DIR}/app/view
  ${PROJECT_SOURCE_DIR}/wizard ${PROJECT_SOURCE_DIR}/monitor)
add_custom_target(pdk_update_translations
  COMMAND Qt6::lupdate -I ${PROJECT_SOURCE_DIR} -locations none -no-obsolete -extensions cpp,hpp
          ${pdk_gui_source_dirs} -ts ${pdk_ts_files}
  COMMENT "Updating translations/*.ts from the GUI sources"
  VERBATIM)
