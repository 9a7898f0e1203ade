# libs/post: tables, reference values, comparisons and plots.
sfrc_add_library(post SOURCES src/table.cpp src/reference.cpp src/effective_table.cpp src/plot.cpp src/reports.cpp src/delamination.cpp src/delamination_report.cpp src/bending_report.cpp src/report_folder.cpp
  PUBLIC_DEPS sfrc::core sfrc::io)
