# A project outside segrheo that uses the installed package (tests/install/install_consumer.sh).
cmake_minimum_required(VERSION 3.25)
project(segrheo_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(segrheo 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE segrheo::study)
