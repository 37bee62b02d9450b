#pragma once
// operator<< for the core's types, so failed tests and messages print values.
// Quaternions print w first and say so: "wxyz(1, 0, 0, 0)".
#include <ostream>

#include "versor/quat/angle.hpp"
#include "versor/quat/euler.hpp"
#include "versor/quat/quaternion.hpp"
#include "versor/quat/rotation.hpp"

namespace versor {

template <class T>
std::ostream& operator<<(std::ostream& out, const Quaternion<T>& q) {
    return out << "wxyz(" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << ")";
}
template <class T>
std::ostream& operator<<(std::ostream& out, Radians<T> a) {
    return out << a.value << " rad";
}
template <class T>
std::ostream& operator<<(std::ostream& out, Degrees<T> a) {
    return out << a.value << " deg";
}
inline std::ostream& operator<<(std::ostream& out, EulerOrder order) { return out << name(order); }
inline std::ostream& operator<<(std::ostream& out, EulerConvention c) { return out << name(c); }
template <class T>
std::ostream& operator<<(std::ostream& out, const EulerAngles<T>& e) {
    return out << "euler(" << e.first.value << ", " << e.second.value << ", " << e.third.value << " rad)";
}
template <class T>
std::ostream& operator<<(std::ostream& out, const AxisAngle<T>& a) {
    return out << "axis(" << a.axis.x << ", " << a.axis.y << ", " << a.axis.z << ") angle " << a.angle;
}
template <class T>
std::ostream& operator<<(std::ostream& out, const SwingTwist<T>& st) {
    return out << "swing " << st.swing << " twist " << st.twist;
}

}  // namespace versor
