sfrc_add_test(test_delamination LABEL unit SOURCES test_delamination.cpp DEPS sfrc::post)
sfrc_add_test(test_reports LABEL unit SOURCES test_reports.cpp DEPS sfrc::post)
sfrc_add_test(test_delamination_report LABEL unit SOURCES test_delamination_report.cpp DEPS sfrc::post)
sfrc_add_test(test_bending_report LABEL unit SOURCES test_bending_report.cpp DEPS sfrc::post)
