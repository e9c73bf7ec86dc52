// hamilton/detail/slerp_tables.hpp - the polynomial coefficients of the
// trigonometry-free slerp, shared by interpolation.hpp and batch.hpp.
#ifndef HAMILTON_DETAIL_SLERP_TABLES_HPP
#define HAMILTON_DETAIL_SLERP_TABLES_HPP

#include <array>

#include "hamilton/config.hpp"

namespace hamilton::detail {

// Coefficients of the trigonometry-free slerp (tools/gen_slerp_polys.py: Chebyshev
// interpolants computed in long double, lowest degree first). atan(r)/r in u = r^2 on
// [0, tan^2(pi/8)]; sin(x)/x and cos(x) in u = x^2 on [0, (pi/2)^2]. Largest errors as
// shipped (coefficients rounded to T and evaluated in T by Estrin's scheme, as below;
// relative for atan and sin, absolute for cos), printed by the script: double 2.1e-16,
// 3.2e-16, 2.4e-16; float 9.3e-8, 1.8e-7, 1e-7, i.e. one or two roundings each.
template <class T>
struct SlerpPolys;
template <>
struct SlerpPolys<double> {
  static constexpr double atan[] = {
      9.9999999999999999962e-01,  -3.3333333333333186116e-01, 1.9999999999953013432e-01,
      -1.4285714280194097390e-01, 1.1111110783115909221e-01,  -9.0908977171899172215e-02,
      7.6920588888383648992e-02,  -6.6630828718621029657e-02, 5.8476993626017548509e-02,
      -5.0383258109415736928e-02, 3.8037416227136096702e-02,  -1.7875753189628084979e-02};
  static constexpr double sinc[] = {
      9.9999999999999999957e-01,  -1.6666666666666664501e-01, 8.3333333333331434832e-03,
      -1.9841269841200594432e-04, 2.7557319210530224524e-06,  -2.5052106862090310338e-08,
      1.6058940476876638034e-10,  -7.6430312302004505001e-13, 2.7217069079905161291e-15};
  static constexpr double cos[] = {
      9.9999999999999999604e-01,  -4.9999999999999973516e-01, 4.1666666666663839983e-02,
      -1.3888888888772122109e-03, 2.4801587277329333591e-05,  -2.7557316386510558560e-07,
      2.0876561709960274599e-09,  -1.1462899952768789528e-11, 4.6089643962727173722e-14};
};
template <>
struct SlerpPolys<float> {
  static constexpr float atan[] = {9.9999999937122815562e-01f, -3.3333306893048511948e-01f,
                                   1.9998183041083138054e-01f, -1.4239532669647758837e-01f,
                                   1.0569828806406349698e-01f, -6.0263052276402893748e-02f};
  static constexpr float sinc[] = {9.9999999569880901985e-01f, -1.6666657947846012027e-01f,
                                   8.3330501706717830807e-03f, -1.9809017408678554540e-04f,
                                   2.6051076353357842526e-06f};
  static constexpr float cos[] = {9.9999999977915403197e-01f, -4.9999999355437856484e-01f,
                                  4.1666636159723188839e-02f, -1.3888360284402972168e-03f,
                                  2.4760109673158089582e-05f, -2.6050657493696640274e-07f};
};

// The same tables as data members, for CUDA device code (see slerp_short_poly).
template <class T>
struct SlerpPolysCopy {
  decltype(std::to_array(SlerpPolys<T>::atan)) atan = std::to_array(SlerpPolys<T>::atan);
  decltype(std::to_array(SlerpPolys<T>::sinc)) sinc = std::to_array(SlerpPolys<T>::sinc);
  decltype(std::to_array(SlerpPolys<T>::cos)) cos = std::to_array(SlerpPolys<T>::cos);
};

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_SLERP_TABLES_HPP
