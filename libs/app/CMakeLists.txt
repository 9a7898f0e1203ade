# libs/app: the command-line front end shared by all tools (CLI11 stays private here).
sfrc_add_library(app SOURCES src/tool.cpp PUBLIC_DEPS sfrc::core sfrc::parallel PRIVATE_DEPS sfrc::io CLI11::CLI11)
