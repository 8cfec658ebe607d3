add_executable(segrheo segrheo_main.cpp)
target_link_libraries(segrheo PRIVATE segrheo::segrheo segrheo_study segrheo_calibrate CLI11::CLI11 segrheo_warnings)
