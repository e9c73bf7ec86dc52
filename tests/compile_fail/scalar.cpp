// A class template of hamilton named with a scalar that is not Real must not compile, and
// the diagnostic must name the concept. HAMILTON_CASE picks the case; with
// HAMILTON_CONTROL the same lines use double and must compile (so a failure means the
// scalar, not a broken file). Run by tests/check_compile_fail.cmake.
#include <complex>
#include <string>

#include <hamilton/hamilton.hpp>

#if defined(HAMILTON_CONTROL)
using Bad = double;
#elif HAMILTON_CASE == 1
using Bad = int;
#elif HAMILTON_CASE == 2
using Bad = std::string;
#elif HAMILTON_CASE == 3
using Bad = std::complex<double>;
#else
using Bad = unsigned char;
#endif

#if HAMILTON_CASE == 1
hamilton::UnitQuaternion<Bad> q;
#elif HAMILTON_CASE == 2
hamilton::Quaternion<Bad> q;
#elif HAMILTON_CASE == 3
hamilton::Vector3<Bad> v;
#else
hamilton::Matrix3<Bad> m;
#endif
