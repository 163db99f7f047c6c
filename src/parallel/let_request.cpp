//! The requester boxes of the locally essential tree (parallel/let_detail.hpp):
//! what each process's walk groups may look at, which the owners export for.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "parallel/let_detail.hpp"

namespace virial::parallel::let_detail {
namespace {

//! The runs of small siblings of tree::walk_groups, found on the top tree:
//! the walk groups that may hold particles of several processes.
void visit(const std::vector<Top>& tops, int ti, std::vector<std::vector<int>>& runs) {
  const Top& t = tops[static_cast<std::size_t>(ti)];
  bool open = false;
  std::uint64_t cur = 0;
  for (int k = 0; k < kK; ++k) {
    const Top& c = tops[static_cast<std::size_t>(t.child[k])];
    if (c.count == 0) continue;
    if (c.count > kGroup) {
      open = false;
      continue;
    }
    if (open && cur + c.count <= kGroup) {
      runs.back().push_back(t.child[k]);
      cur += c.count;
    } else {
      runs.push_back({t.child[k]});
      cur = c.count;
      open = true;
    }
  }
  for (int k = 0; k < kK; ++k) {
    const Top& c = tops[static_cast<std::size_t>(t.child[k])];
    if (c.count <= kGroup) continue;
    if (c.kind == Top::Split) visit(tops, t.child[k], runs);
    if (c.kind == Top::Leaf) runs.push_back({t.child[k]});  // a fat leaf at maximum depth
  }
}

}  // namespace

// 5. Groups that hold particles of several processes (tree::walk_groups's
// runs of small siblings, found on the top tree): each member process walks
// for the whole group's box, so its requester box takes in the group. The
// other members' cells then lie inside that box, so the export opens them
// down to their particles: the group is there in full, as on one process.
// Time bins: the boxes of the active particles only (a group walks for
// its active particles' box), the smallest |a_old| of all (a group's
// criterion takes it over all its particles, which may lie in cells
// without active ones).
std::vector<Request> requests(const TopTree& top, int processes) {
  const std::vector<NodeRec>& all = top.all;
  const std::vector<ActiveBox>& all_active = top.all_active;
  const std::vector<Top>& tops = top.tops;
  std::vector<Request> req(static_cast<std::size_t>(processes));
  for (std::size_t g = 0; g < all.size(); ++g) {
    Request& rq = req[static_cast<std::size_t>(all[g].owner)];
    if (all[g].count > 0) rq.a_min = std::min(rq.a_min, all[g].a_min);
    const ActiveBox& ab = all_active[g];
    if (ab.count > 0)
      rq.add(V(ab.lo[0], ab.lo[1], ab.lo[2]), V(ab.hi[0], ab.hi[1], ab.hi[2]), all[g].a_min);
  }
  std::vector<std::vector<int>> runs;
  if (tops[0].count <= kGroup || tops[0].kind == Top::Leaf)
    runs.push_back({0});
  else if (tops[0].kind == Top::Split)
    visit(tops, 0, runs);
  // A shared group walks on each member process with active particles in
  // it, and its own pairs take every member, active or not: such a process
  // gets the whole group's box (all its particles), so that the other
  // members' cells are opened down to their particles there.
  for (const auto& run : runs) {
    std::vector<int> owners, active_owners;
    Request box;
    for (const int ti : run) {
      const Top& t = tops[static_cast<std::size_t>(ti)];
      for (std::size_t g = t.ca; g < t.cb; ++g) {
        if (all[g].count == 0) continue;
        const int q = all[g].owner;
        if (std::find(owners.begin(), owners.end(), q) == owners.end()) owners.push_back(q);
        if (all_active[g].count > 0 &&
            std::find(active_owners.begin(), active_owners.end(), q) == active_owners.end())
          active_owners.push_back(q);
      }
      if (t.count > 0) box.add(t.lo, t.hi, t.a_min);
    }
    if (owners.size() < 2) continue;
    for (const int q : active_owners)
      req[static_cast<std::size_t>(q)].add(box.lo, box.hi, box.a_min);
  }
  return req;
}

}  // namespace virial::parallel::let_detail
