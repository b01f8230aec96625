# SPDX-License-Identifier: BSD-3-Clause
# A project outside mcdpr that uses its installed package, as a lab's own code would.
cmake_minimum_required(VERSION 3.25)
project(mcdpr_consumer LANGUAGES CXX)
# No C++ standard set here: mcdpr::core states the one its headers need.
find_package(mcdpr 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mcdpr::core mcdpr::io mcdpr::ipopt)
