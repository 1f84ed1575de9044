# A project of its own that uses an installed versor as any other would (docs/building.md, Installing):
#   cmake -S tests/install/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<versor's prefix>
cmake_minimum_required(VERSION 3.25)
project(versor_consumer LANGUAGES CXX)

find_package(versor 0.1 CONFIG REQUIRED COMPONENTS engine ga_batch runtime audio)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE versor::engine versor::ga_batch versor::runtime versor::audio)
