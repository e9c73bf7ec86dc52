// SPDX-License-Identifier: MIT
// hamilton/detail/lie_mean.hpp - the weighted geodesic (Karcher) mean on any Lie group that
// has the shape of docs/adding-a-group.md, through its `Group` descriptor: the iteration
//   x <- x Exp(delta),   delta = sum_i w_i (x_i (-) x) / sum_i w_i,
// the fixed point of which is the element whose right-tangent residuals average to zero
// (Pennec, "Intrinsic statistics on Riemannian manifolds", 2006; the bi-invariant form on
// groups: Pennec and Arsigny, "Exponential barycenters of the canonical Cartan connection",
// 2013). It converges linearly from the start point chosen below when the inputs lie in a
// ball of rotation radius below pi / 2 (Manton, 2004); beyond, it stops at the cap.
#ifndef HAMILTON_DETAIL_LIE_MEAN_HPP
#define HAMILTON_DETAIL_LIE_MEAN_HPP

#include <cstddef>
#include <limits>
#include <span>
#include <type_traits>

#include "hamilton/config.hpp"
#include "hamilton/math.hpp"

namespace hamilton::detail::lie {

/// The result of iterated_mean: the mean, the iterations it took, and whether the stopping
/// rule (not the cap) ended the loop.
template <class Element>
struct MeanResult {
  Element mean;                ///< the weighted mean
  std::size_t iterations = 0;  ///< steps taken
  bool converged = false;      ///< the step met the stopping rule before the cap
};

/// The most iterations iterated_mean takes.
inline constexpr std::size_t mean_max_iterations = 64;

// The weighted geodesic mean of xs (weights as hamilton::average documents them: finite,
// >= 0, as many as xs; none given means all 1).
// - Start: the input of the largest weight (the first of equal ones).
// - Stopping rule: after a step delta, stop when |delta| <= 4 eps (1 + r), with r the
//   largest |x_i (-) x_0| seen in the first step (the data's own scale, so translations in
//   any unit converge alike), or when |delta| does not fall below the previous step's (the
//   rounding floor is reached), or after mean_max_iterations steps.
// - Empty input or all weights zero: the identity. A NaN anywhere: NaN (the loop ends at
//   the first step, as no comparison with NaN holds).
template <class G, class T>
HAMILTON_HOST_DEVICE constexpr MeanResult<typename G::template Element<T>> iterated_mean(
    std::span<const typename G::template Element<T>> xs, std::span<const T> weights) noexcept {
  using Element = typename G::template Element<T>;
  using Tangent = typename G::template Tangent<T>;
  const bool weighted = !weights.empty();
  HAMILTON_ASSERT(!weighted || weights.size() == xs.size(), "mean: as many weights as elements");
  const auto weight = [&](std::size_t i) -> T {
    return weighted ? (i < weights.size() ? weights[i] : T(1)) : T(1);
  };
  MeanResult<Element> result{Element::identity(), 0, true};
  if (xs.empty()) return result;
  T total = T(0);
  std::size_t start = 0;
  T best = weight(0);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const T w = weight(i);
    HAMILTON_ASSERT(w >= T(0) && hamilton::math::detail::exactly_equal(w - w, T(0)),
                    "mean: weights must be finite and >= 0");
    total += w;
    if (w > best) {
      best = w;
      start = i;
    }
  }
  if (hamilton::math::detail::exactly_equal(total, T(0))) return result;
  Element x = xs[start];
  T scale = T(0);  // squared: (1 + r)^2
  T previous = std::numeric_limits<T>::infinity();
  const T eps = std::numeric_limits<T>::epsilon();
  result.converged = false;
  for (std::size_t k = 0; k < mean_max_iterations; ++k) {
    Tangent delta{};
    T r2 = T(0);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const Tangent d = G::minus(xs[i], x);
      if (k == 0) {
        const T n2 = d.squared_norm();
        r2 = n2 > r2 ? n2 : r2;
      }
      delta = delta + d * (weight(i) / total);
    }
    if (k == 0) {
      const T r = hamilton::math::sqrt(r2);
      scale = (T(1) + r) * (T(1) + r);
    }
    x = G::plus(x, delta);
    result.iterations = k + 1;
    const T step = delta.squared_norm();
    if (step <= T(16) * eps * eps * scale) {
      result.converged = true;
      break;
    }
    if (!(step < previous)) {
      // The rounding floor: the step stopped shrinking (or is NaN). Converged if the
      // floor is small against the data, which a NaN is not.
      result.converged = step <= T(1024) * eps * eps * scale;
      break;
    }
    previous = step;
  }
  result.mean = x;
  return result;
}

}  // namespace hamilton::detail::lie

#endif  // HAMILTON_DETAIL_LIE_MEAN_HPP
