cmake_minimum_required(VERSION 3.23)
project(lego_consumer_add_subdirectory LANGUAGES CXX)
add_subdirectory(${LEGO_SOURCE} lego)  # not top level: lego's tests, benchmarks and install stay off
add_executable(consumer ../consumer.cpp)
target_link_libraries(consumer PRIVATE lego::lego)
