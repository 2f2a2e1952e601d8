laylearn_add_tests(learners laylearn_learn)
# The CMA-ES check against pagmo2's cmaes (Debian libpagmo-dev).
find_package(Pagmo REQUIRED)
target_link_libraries(learners_tests PRIVATE Pagmo::pagmo)
