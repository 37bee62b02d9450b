#pragma once
// The whole quaternion core.
#include "versor/quat/angle.hpp"
#include "versor/quat/euler.hpp"
#include "versor/quat/interpolation.hpp"
#include "versor/quat/io.hpp"
#include "versor/quat/quaternion.hpp"
#include "versor/quat/rotation.hpp"
