# The tests of the three rooms that were one (runs, layered, compare) share their fixtures here.
laylearn_add_tests(layered laylearn_runs laylearn_layered laylearn_compare)
