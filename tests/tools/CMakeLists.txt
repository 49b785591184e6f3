# The `bargepilot` command line itself (its subcommands are tested beside their libraries).
bargepilot_add_test(tools_cli_test SOURCES cli_test.cpp)
add_dependencies(tools_cli_test bargepilot)
