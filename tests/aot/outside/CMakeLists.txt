# A project outside safemotion that builds a planner for its own robot: one find_package, one
# function call (docs/AOT.md). tests/aot builds it against an installed copy of safemotion, for
# the two-link pendulum (models/test/pendulum2.urdf), which no shipped kernel set covers.
cmake_minimum_required(VERSION 3.25)
project(safemotion_outside LANGUAGES CXX)

find_package(safemotion 0.1 REQUIRED)

set(ROBOT_URDF ${CMAKE_CURRENT_SOURCE_DIR}/../../../models/test/pendulum2.urdf CACHE FILEPATH
    "the robot's URDF")
safemotion_add_planner(pendulum_planner URDF ${ROBOT_URDF} ROOT base TIP tip)
