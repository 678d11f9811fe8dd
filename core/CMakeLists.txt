# The base every layer may use: Vec3 (Eigen), the error types, fast math, vector lanes, the worker pool and
# a seeded generator. Nothing here includes any other folder of pdamp.
add_library(pdamp_core STATIC WorkerPool.cpp)
target_include_directories(pdamp_core PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(pdamp_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE pdamp_warnings)
