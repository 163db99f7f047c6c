#pragma once
//! A periodic cell list for fixed-radius neighbour queries in a box: the
//! generators' own neighbour search (glass relaxation, density checks), so
//! that ics/ does not wait for the tree. Cells are cutoff/2 wide and a query
//! visits the 5^Dim cells around a point (fewer, without repeats, when a
//! dimension has fewer than five cells). Positions are copied in cell order,
//! so that a query reads contiguous memory.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/box.hpp"
#include "core/vec.hpp"

namespace virial::ics {

//! Fixed-radius neighbour queries over a snapshot of positions (copied in).
template <int Dim>
class CellList {
 public:
  //! Bins pos into cells of a periodic box for queries of radius cutoff [L].
  //! Throws InputError when cutoff > half the smallest side (minimum image fails).
  CellList(std::span<const Vec<Dim>> pos, const Box<Dim>& box, double cutoff);

  //! Calls f(j, dx, r2) for every particle j with |x - x_j| < cutoff, where
  //! dx = x - x_j (nearest image) and r2 = |dx|^2; includes x's own particle.
  template <class F>
  void for_each_neighbour(const Vec<Dim>& x, F&& f) const {
    constexpr int kReach = 2;
    std::array<std::array<int, 2 * kReach + 1>, Dim> nb;
    std::array<int, Dim> nnb;
    for (int d = 0; d < Dim; ++d) {
      const int c = cell_coord(x[d], d);
      nnb[d] = 0;
      for (int o = -kReach; o <= kReach; ++o) {
        const int v = ((c + o) % ncell_[d] + ncell_[d]) % ncell_[d];
        bool seen = false;
        for (int k = 0; k < nnb[d]; ++k) seen |= (nb[d][k] == v);
        if (!seen) nb[d][nnb[d]++] = v;
      }
    }
    const double c2 = cutoff_ * cutoff_;
    std::array<int, Dim> k{};
    while (true) {
      std::size_t cell = 0;
      for (int d = Dim - 1; d >= 0; --d) cell = cell * ncell_[d] + nb[d][k[d]];
      for (std::uint32_t a = start_[cell]; a < start_[cell + 1]; ++a) {
        const Vec<Dim> dx = box_.separation(x, sorted_[a]);
        const double r2 = dx.squaredNorm();
        if (r2 < c2) f(index_[a], dx, r2);
      }
      int d = 0;
      while (d < Dim && ++k[d] == nnb[d]) k[d++] = 0;
      if (d == Dim) break;
    }
  }

  //! The query radius [L].
  double cutoff() const { return cutoff_; }
  //! Particle indices in cell order (a good memory order for the caller).
  std::span<const std::uint32_t> order() const { return index_; }

 private:
  int cell_coord(double x, int d) const {
    int c = static_cast<int>(x / width_[d]);
    return c < 0 ? 0 : (c >= ncell_[d] ? ncell_[d] - 1 : c);
  }

  Box<Dim> box_;
  double cutoff_;
  std::array<int, Dim> ncell_;
  std::array<double, Dim> width_;
  std::vector<std::uint32_t> start_;  //!< first slot of each cell (size cells + 1)
  std::vector<std::uint32_t> index_;  //!< particle indices sorted by cell
  std::vector<Vec<Dim>> sorted_;      //!< positions in the order of index_
};

extern template class CellList<1>;
extern template class CellList<2>;
extern template class CellList<3>;

}  // namespace virial::ics
