# The workstation's translations.
# app_lib: the bench descriptions are the composition root's own.
starbench_qtest(ui_i18n_test ui SOURCES ui/i18n_test.cpp LIBS app_lib)
target_compile_definitions(ui_i18n_test PRIVATE
  STARBENCH_TS_FILE="${PROJECT_SOURCE_DIR}/resources/translations/starbench_zh_CN.ts")

# Switching the language while the workstation runs.
starbench_qtest(ui_language_switch_test ui SOURCES ui/language_switch_test.cpp LIBS app_lib)
