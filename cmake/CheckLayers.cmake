# SPDX-License-Identifier: BSD-3-Clause
# cmake -DROOT=<source tree> -P CheckLayers.cmake: the configure step's layer check, on any tree.
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/Layers.cmake)
mcdpr_check_layers(${ROOT})
message(STATUS "Layers: every include points down")
