//! k-th nearest neighbour distances with a k-d tree (Friedman, Bentley &
//! Finkel 1977, ACM TOMS 3, 209: branch and bound with the nearer child first).
#include "render/neighbour_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace virial::render {
namespace {

constexpr int kLeafSize = 8;

struct Node {
  std::array<double, 3> lo{}, hi{};  //!< bounding box of the node's points
  std::uint32_t begin = 0, end = 0;  //!< its points: order[begin, end)
  std::int32_t left = -1, right = -1;
};

class KdTree {
 public:
  KdTree(const std::vector<Vec<3>>& pos, const Box<3>& box) : pos_(pos), box_(box) {
    order_.resize(pos.size());
    std::iota(order_.begin(), order_.end(), std::uint32_t{0});
    nodes_.reserve(2 * pos.size() / kLeafSize + 2);
    build(0, static_cast<std::uint32_t>(pos.size()));
  }

  //! The k-th smallest distance from point i to the points (itself included).
  double kth_distance(std::size_t i, int k, std::vector<double>& heap,
                      std::vector<std::pair<std::int32_t, double>>& stack) const {
    const Vec<3>& q = pos_[i];
    heap.clear();
    stack.clear();
    stack.emplace_back(0, 0.0);
    double bound = std::numeric_limits<double>::infinity();
    while (!stack.empty()) {
      const auto [id, d2] = stack.back();
      stack.pop_back();
      if (d2 >= bound) continue;
      const Node& n = nodes_[id];
      if (n.left < 0) {
        for (std::uint32_t a = n.begin; a < n.end; ++a) {
          const double r2 = distance2(q, pos_[order_[a]]);
          if (static_cast<int>(heap.size()) < k) {
            heap.push_back(r2);
            std::push_heap(heap.begin(), heap.end());
            if (static_cast<int>(heap.size()) == k) bound = heap.front();
          } else if (r2 < heap.front()) {
            std::pop_heap(heap.begin(), heap.end());
            heap.back() = r2;
            std::push_heap(heap.begin(), heap.end());
            bound = heap.front();
          }
        }
        continue;
      }
      const double dl = box_distance2(q, nodes_[n.left]);
      const double dr = box_distance2(q, nodes_[n.right]);
      // The nearer child is popped first.
      if (dl <= dr) {
        stack.emplace_back(n.right, dr);
        stack.emplace_back(n.left, dl);
      } else {
        stack.emplace_back(n.left, dl);
        stack.emplace_back(n.right, dr);
      }
    }
    return std::sqrt(heap.front());
  }

 private:
  std::int32_t build(std::uint32_t begin, std::uint32_t end) {
    const auto id = static_cast<std::int32_t>(nodes_.size());
    nodes_.emplace_back();
    Node n;
    n.begin = begin;
    n.end = end;
    n.lo.fill(std::numeric_limits<double>::infinity());
    n.hi.fill(-std::numeric_limits<double>::infinity());
    for (std::uint32_t a = begin; a < end; ++a)
      for (int d = 0; d < 3; ++d) {
        n.lo[d] = std::min(n.lo[d], pos_[order_[a]][d]);
        n.hi[d] = std::max(n.hi[d], pos_[order_[a]][d]);
      }
    if (end - begin > static_cast<std::uint32_t>(kLeafSize)) {
      int axis = 0;
      for (int d = 1; d < 3; ++d)
        if (n.hi[d] - n.lo[d] > n.hi[axis] - n.lo[axis]) axis = d;
      const std::uint32_t mid = begin + (end - begin) / 2;
      std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                       [&](std::uint32_t a, std::uint32_t b) {
                         return pos_[a][axis] < pos_[b][axis] ||
                                (pos_[a][axis] == pos_[b][axis] && a < b);
                       });
      n.left = build(begin, mid);
      n.right = build(mid, end);
    }
    nodes_[id] = n;
    return id;
  }

  double distance2(const Vec<3>& a, const Vec<3>& b) const {
    double s = 0;
    for (int d = 0; d < 3; ++d) {
      double x = a[d] - b[d];
      if (box_.periodic) x -= box_.size[d] * std::round(x / box_.size[d]);
      s += x * x;
    }
    return s;
  }

  //! Squared distance from q to the node's box (to its nearest periodic image).
  double box_distance2(const Vec<3>& q, const Node& n) const {
    double s = 0;
    for (int d = 0; d < 3; ++d) {
      auto gap = [&](double x) { return std::max({0.0, n.lo[d] - x, x - n.hi[d]}); };
      double g = gap(q[d]);
      if (box_.periodic) g = std::min({g, gap(q[d] + box_.size[d]), gap(q[d] - box_.size[d])});
      s += g * g;
    }
    return s;
  }

  const std::vector<Vec<3>>& pos_;
  const Box<3>& box_;
  std::vector<std::uint32_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace

std::vector<double> kth_nearest_distance(const std::vector<Vec<3>>& pos, const Box<3>& box, int k) {
  std::vector<double> out(pos.size(), 0.0);
  if (pos.empty() || k < 1) return out;
  k = std::min<int>(k, static_cast<int>(pos.size()));
  const KdTree tree(pos, box);
  const auto n = static_cast<std::ptrdiff_t>(pos.size());
#pragma omp parallel
  {
    std::vector<double> heap;
    std::vector<std::pair<std::int32_t, double>> stack;
    heap.reserve(k);
#pragma omp for schedule(dynamic, 256)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      out[i] = tree.kth_distance(static_cast<std::size_t>(i), k, heap, stack);
  }
  return out;
}

}  // namespace virial::render
