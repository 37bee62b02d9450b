#pragma once
// Conversions between versor::Quaternion and glm::qua. GLM's own quaternion
// constructor takes (w, x, y, z) or (x, y, z, w) depending on a macro; these
// go through named components only, so they are right under either setting.
#include <glm/gtc/quaternion.hpp>

#include "versor/quat/quaternion.hpp"

namespace versor {

template <class T>
glm::qua<T, glm::defaultp> toGlm(const Quaternion<T>& q) {
    glm::qua<T, glm::defaultp> g;
    g.w = q.w(), g.x = q.x(), g.y = q.y(), g.z = q.z();
    return g;
}

template <class T>
Quaternion<T> fromGlm(const glm::qua<T, glm::defaultp>& g) {
    return Quaternion<T>::fromWxyz(g.w, g.x, g.y, g.z);
}

}  // namespace versor
