// SPDX-License-Identifier: BSD-3-Clause
// Internal: what the pose blocks of both transcriptions index their points by (PointLayout),
// and the block of an element (nlp::ElementComponent, exact derivatives by automatic
// differentiation of each element's templated Evaluate).
#pragma once

#include <concepts>
#include <memory>
#include <string>

#include "mcdpr/nlp/element_component.h"

namespace mcdpr::detail {

inline std::string Step(int node) { return "step " + std::to_string(node + 1); }

// The pose constraints hold at the points of a layout: the paper's nodes 2..N, and in the
// differential-drive transcription its nodes and the points between them. A Layout gives
//   num_points(), bases(), PlatformVar(q, a), BaseVar(q, j, a), CapacityVar(q, j),
//   MarginVar(q), PointName(q), and kHeadingVariables with HeadingVar(q, j) when it has them
// (the paper's bases keep fixed headings, given to the tipping block).
template <class L>
concept PointLayout = requires(const L& l, int q, int j) {
  { l.num_points() } -> std::convertible_to<int>;
  { l.bases() } -> std::convertible_to<int>;
  { l.PlatformVar(q, j) } -> std::convertible_to<int>;
  { l.BaseVar(q, j, 0) } -> std::convertible_to<int>;
  { l.CapacityVar(q, j) } -> std::convertible_to<int>;
  { l.MarginVar(q) } -> std::convertible_to<int>;
  { l.PointName(q) } -> std::convertible_to<std::string>;
  { L::kHeadingVariables } -> std::convertible_to<bool>;
};

// Elements over (point, base j): the common indexing of the per-base blocks.
template <PointLayout L>
struct PerPointBase {
  L layout;
  int num_elements() const { return layout.num_points() * layout.bases(); }
  int Point(int e) const { return e / layout.bases(); }
  int Base(int e) const { return e % layout.bases(); }
};

template <class E>
std::unique_ptr<nlp::Component> Block(const std::string& name, E element,
                                      nlp::Sum sum = nlp::Sum::kNo) {
  return std::make_unique<nlp::ElementComponent<E>>(name, std::move(element), sum);
}

}  // namespace mcdpr::detail
