// SPDX-License-Identifier: MIT
// hamilton/detail/slerp_tables.hpp - the polynomial coefficients of the
// trigonometry-free slerp, shared by interpolation.hpp and batch.hpp.
#ifndef HAMILTON_DETAIL_SLERP_TABLES_HPP
#define HAMILTON_DETAIL_SLERP_TABLES_HPP

#include <array>

#include "hamilton/config.hpp"

namespace hamilton::detail {

// Coefficients of the trigonometry-free slerp (tools/gen_slerp_polys.py: Chebyshev
// interpolants computed in long double, lowest degree first), in w = |b' - a|^2 on [0, 2]
// for unit a, b' with a.b' >= 0, where the angle between them is theta = 2 asin(sqrt(w)/2)
// in [0, pi/2]:
//   angle2    theta^2 / w            (degree 20 for double, 9 for float)
//   inv_sinc  theta / sin(theta)     (degree 20, 9)
// and in u = x^2 on [0, (pi/2)^2] (x = t theta)
//   sinc      sin(x) / x             (degree 8, 5)
//   cos       cos(x)                 (degree 8, 5; its constant term rounds to 1 exactly).
// Largest errors as shipped (coefficients rounded to T and evaluated in T by Estrin's scheme,
// as below; relative, absolute for cos), printed by the script: double 4.8e-16, 4.5e-16,
// 3.2e-16, 2.4e-16; float 2.1e-7, 2.1e-7, 1.5e-7, 1e-7, i.e. one or two roundings each. The
// two tables in w, and the two in u, have the same lengths, so that one register can evaluate
// each pair.
template <class T>
struct SlerpPolys;
template <>
struct SlerpPolys<double> {
  static constexpr double angle2[] = {
      1.0000000000000000001e+00,  8.3333333333333150898e-02,  1.1111111111130963093e-02,
      1.7857142850389796335e-03,  3.1746032872756557421e-04,  6.0124949178775904148e-05,
      1.1893582449386016250e-05,  2.4249356228456121408e-06,  5.1821086057018829246e-07,
      8.3075559035477877220e-08,  7.0071966691366758919e-08,  -6.1672068926578118881e-08,
      7.5688306208500036186e-08,  -6.4701472597617466682e-08, 4.4106187940024759478e-08,
      -2.3011729791530147591e-08, 9.1110579398494857209e-09,  -2.6410617185287524728e-09,
      5.3167899712510309957e-10,  -6.6583606353344207267e-11, 3.9685503560620071808e-12};
  static constexpr double inv_sinc[] = {
      1.0000000000000000260e+00,  1.6666666666665497327e-01,  3.3333333334195738693e-02,
      7.1428571177494007674e-03,  1.5873019728003344304e-03,  3.6074675019199842826e-04,
      8.3272576354747798678e-05,  1.9326415222260079610e-05,  4.8866888273104134572e-06,
      3.2134307751403526892e-07,  1.6603848254399216376e-06,  -1.9406381227245129093e-06,
      2.2440307866051989991e-06,  -1.9355220744186158156e-06, 1.3138730012111447345e-06,
      -6.8501912578323667512e-07, 2.7057659346936480644e-07,  -7.8247081026190590773e-08,
      1.5692420230975369036e-08,  -1.9556805698682312921e-09, 1.1552849682196947037e-10};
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
  static constexpr float angle2[] = {9.9999999929305337078e-01f,  8.3333403868519764353e-02f,
                                     1.1109960560598035112e-02f,  1.7929201201178160796e-03f,
                                     2.9482303554370166601e-04f,  1.0031072314042664519e-04f,
                                     -3.0515064961325784326e-05f, 2.9069892249860944389e-05f,
                                     -8.8777718649887815701e-06f, 1.6174891539551261577e-06f};
  static constexpr float inv_sinc[] = {9.9999998973468739614e-01f,  1.6666769071695549482e-01f,
                                       3.3316643063752707120e-02f,  7.2472251892195903002e-03f,
                                       1.2602181128281459304e-03f,  9.3934924908699300237e-04f,
                                       -5.2426559048449148531e-04f, 3.9824811308979430476e-04f,
                                       -1.2731128411664557888e-04f, 2.1802391066740728354e-05f};
  static constexpr float sinc[] = {9.9999999998291910731e-01f, -1.6666666616815566539e-01f,
                                   8.3333309742075791567e-03f, -1.9840861179319112853e-04f,
                                   2.7525269812279337674e-06f, -2.3889217773160540606e-08f};
  static constexpr float cos[] = {9.9999999977915403197e-01f, -4.9999999355437856484e-01f,
                                  4.1666636159723188839e-02f, -1.3888360284402972168e-03f,
                                  2.4760109673158089582e-05f, -2.6050657493696640274e-07f};
};

// The same tables as data members, for CUDA device code (see slerp_short_poly).
template <class T>
struct SlerpPolysCopy {
  decltype(std::to_array(SlerpPolys<T>::angle2)) angle2 = std::to_array(SlerpPolys<T>::angle2);
  decltype(std::to_array(SlerpPolys<T>::inv_sinc)) inv_sinc =
      std::to_array(SlerpPolys<T>::inv_sinc);
  decltype(std::to_array(SlerpPolys<T>::sinc)) sinc = std::to_array(SlerpPolys<T>::sinc);
  decltype(std::to_array(SlerpPolys<T>::cos)) cos = std::to_array(SlerpPolys<T>::cos);
};

}  // namespace hamilton::detail

#endif  // HAMILTON_DETAIL_SLERP_TABLES_HPP
