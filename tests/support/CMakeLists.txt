# eigenhand_testdata: seeded random grasps and grasps feasible by construction,
# for the tests and for `eigenhand bench analyze`. Not installed and not part
# of eigenhand::eigenhand: a library user gets the pools, not their generators.
add_library(eigenhand_testdata STATIC random_grasps.cpp feasible_grasps.cpp)
target_include_directories(eigenhand_testdata PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(eigenhand_testdata PUBLIC eigenhand_blocks eigenhand_pool)
