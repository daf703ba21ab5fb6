#pragma once
/// \file
/// Run-time-order front ends of the kinematics algorithms, for any Model
/// (SerialChain or KinematicTree): they dispatch to the compile-time forms
/// for orders 0..kMaxDerivativeOrder. Meant for tools (the CLI's `--order K`),
/// not for control loops (the output vector may allocate).

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "predik/multibody/frame_state.hpp"
#include "predik/multibody/kinematic_tree.hpp"
#include "predik/multibody/serial_chain.hpp"

namespace predik {

namespace detail {
template <class F, int... K>
void dispatch_order(int order, F&& f, std::integer_sequence<int, K...>) {
  if (order < 0 || order > kMaxDerivativeOrder)
    throw std::invalid_argument("derivative order " + std::to_string(order) + " out of range [0, " +
                                std::to_string(kMaxDerivativeOrder) + "]");
  (void)((order == K ? (f(std::integral_constant<int, K>{}), true) : false) || ...);
}
}  // namespace detail

/// Forward kinematics with qd = {q, dq, ...} (1 to kMaxDerivativeOrder + 1 vectors).
template <class Model>
void forward_kinematics(const Model& model, typename Model::Data& data, const std::vector<typename Model::Vector>& qd) {
  if (qd.empty()) throw std::invalid_argument("forward_kinematics: no q given");
  detail::dispatch_order(
      static_cast<int>(qd.size()) - 1,
      [&](auto k) {
        constexpr int K = decltype(k)::value;
        std::array<typename Model::Vector, K + 1> a;
        for (int i = 0; i <= K; ++i) a[static_cast<std::size_t>(i)] = qd[static_cast<std::size_t>(i)];
        forward_kinematics<K>(model, data, a);
      },
      std::make_integer_sequence<int, kMaxDerivativeOrder + 1>{});
}

/// out = {J, Jdot, ..., J^{(order)}} at `frame` (see frame_jacobians<Order>).
template <class Model>
void frame_jacobians(const Model& model, const typename Model::Data& data, std::size_t frame, int order,
                     std::vector<typename Model::Jacobian>& out) {
  detail::dispatch_order(
      order,
      [&](auto k) {
        constexpr int K = decltype(k)::value;
        std::array<typename Model::Jacobian, K + 1> a;
        frame_jacobians<K>(model, data, frame, a);
        out.assign(a.begin(), a.end());
      },
      std::make_integer_sequence<int, kMaxDerivativeOrder + 1>{});
}

}  // namespace predik
