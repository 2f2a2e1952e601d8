laylearn_add_tests(eval laylearn_eval laylearn_tasks)
# The command backend's tests start `laylearn robot serve` processes.
add_dependencies(eval_tests laylearn)
