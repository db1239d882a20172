# A C++ program that uses an installed Legato: the wheel's (`legato cmake-prefix` prints the
# CMAKE_PREFIX_PATH) or a plain `cmake --install` of this repository.
#   cmake -S cpp/examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH="$(legato cmake-prefix)"
cmake_minimum_required(VERSION 3.22)
project(legato_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(legato CONFIG REQUIRED)
add_executable(legato_consumer main.cpp)
target_link_libraries(legato_consumer PRIVATE legato::legato_core)
