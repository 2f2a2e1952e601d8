laylearn_add_tests(cli laylearn_core)
# The tests run the real program.
add_dependencies(cli_tests laylearn)
