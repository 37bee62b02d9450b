// The quaternion core on its own: a quarter turn about z takes x to y.
#include <cmath>
#include <iostream>
#include <numbers>

#include "versor/quat/rotation.hpp"

int main() {
    const auto q = versor::fromAxisAngle(versor::Vector3<double>(0, 0, 1), versor::Radians<double>(std::numbers::pi / 2));
    const auto y = versor::rotate(q, versor::Vector3<double>(1, 0, 0));
    std::cout << "x turned a quarter about z: " << std::lround(y.x) << " " << std::lround(y.y) << " " << std::lround(y.z) << "\n";
    return 0;
}
