#include "ics/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/errors.hpp"

namespace virial::ics {

template <int Dim>
CellList<Dim>::CellList(std::span<const Vec<Dim>> pos, const Box<Dim>& box, double cutoff)
    : box_(box), cutoff_(cutoff) {
  if (!box.periodic) throw InputError("ics cell list: needs a periodic box");
  std::size_t ncells = 1;
  for (int d = 0; d < Dim; ++d) {
    if (cutoff > 0.5 * box.size[d])
      throw InputError("ics: neighbour radius " + std::to_string(cutoff) +
                       " exceeds half the box side " + std::to_string(box.size[d]) +
                       "; use more particles (--n) or a larger box");
    ncell_[d] = std::max(1, static_cast<int>(std::floor(2.0 * box.size[d] / cutoff)));
    width_[d] = box.size[d] / ncell_[d];
    ncells *= ncell_[d];
  }
  start_.assign(ncells + 1, 0);
  std::vector<std::uint32_t> cell_of(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    std::size_t cell = 0;
    for (int d = Dim - 1; d >= 0; --d) cell = cell * ncell_[d] + cell_coord(pos[i][d], d);
    cell_of[i] = static_cast<std::uint32_t>(cell);
    ++start_[cell + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) start_[c + 1] += start_[c];
  index_.resize(pos.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < pos.size(); ++i) index_[fill[cell_of[i]]++] = i;
  sorted_.resize(pos.size());
  for (std::size_t a = 0; a < pos.size(); ++a) sorted_[a] = pos[index_[a]];
}

template class CellList<1>;
template class CellList<2>;
template class CellList<3>;

}  // namespace virial::ics
