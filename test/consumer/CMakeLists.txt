# A project outside autodrive that uses it the way a user does: find_package
# and link autodrive::autodrive (libautodrive) into its own executable.
cmake_minimum_required(VERSION 3.16...3.25)
project(autodrive_consumer LANGUAGES CXX)

find_package(autodrive 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE autodrive::autodrive)
