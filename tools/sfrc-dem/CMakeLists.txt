sfrc_add_tool(sfrc-dem DEPS sfrc::dem)
