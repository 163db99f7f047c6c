//! GADGET format-1/-2 binary reader (Springel 2005, GADGET-2 user guide,
//! section 6.4: the header layout and block order).
#include "io/gadget_binary.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "core/dims.hpp"
#include "core/errors.hpp"
#include "io/snapshot_detail.hpp"

namespace virial::io {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& msg) {
  throw InputError("GADGET binary file '" + path + "': " + msg);
}

std::uint32_t bswap32(std::uint32_t x) {
  return (x >> 24) | ((x >> 8) & 0xff00u) | ((x << 8) & 0xff0000u) | (x << 24);
}

struct Block {
  std::size_t offset = 0;  // first data byte
  std::size_t size = 0;    // bytes
};

struct Parsed {
  int format = 1;
  bool swap = false;
  std::array<std::uint64_t, 6> npart{};
  std::array<std::uint64_t, 6> total{};  // npartTotal with its high words (all files)
  std::array<double, 6> mass{};
  double time = 0, redshift = 0, box = 0;
  double omega0 = 0, omega_lambda = 0, hubble_param = 1;
  int num_files = 1;
  int entropy_instead_u = 0;
  std::vector<std::pair<std::string, Block>> blocks;  // in file order
  std::vector<char> bytes;
};

class Reader {
 public:
  Reader(const std::string& path, const std::vector<char>& b, bool swap)
      : path_(path), b_(b), swap_(swap) {}
  std::size_t pos() const { return pos_; }
  bool at_end() const { return pos_ >= b_.size(); }
  std::uint32_t u32(std::size_t at) const {
    std::uint32_t x;
    std::memcpy(&x, b_.data() + at, 4);
    return swap_ ? bswap32(x) : x;
  }
  // Reads one Fortran record and returns its data extent; `what` names it in errors.
  Block record(const std::string& what) {
    if (pos_ + 4 > b_.size())
      fail(path_, "block " + what + ": file ends before the block starts (truncated file)");
    const std::uint32_t n = u32(pos_);
    if (pos_ + 8 + static_cast<std::size_t>(n) > b_.size())
      fail(path_, "block " + what + ": record marker says " + std::to_string(n) +
                      " bytes but the file ends after " + std::to_string(b_.size() - pos_ - 4) +
                      " (truncated file)");
    const std::uint32_t tail = u32(pos_ + 4 + n);
    if (tail != n)
      fail(path_, "block " + what + ": leading and trailing record markers differ (" +
                      std::to_string(n) + " vs " + std::to_string(tail) +
                      "; damaged file or wrong block size)");
    Block blk{pos_ + 4, n};
    pos_ += 8 + static_cast<std::size_t>(n);
    return blk;
  }

 private:
  const std::string& path_;
  const std::vector<char>& b_;
  bool swap_;
  std::size_t pos_ = 0;
};

std::vector<char> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError("cannot open '" + path + "': no such file or not readable");
  const std::streamoff size = in.tellg();
  if (size < 0) fail(path, "cannot determine the file size");
  std::vector<char> b(static_cast<std::size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(b.data(), size)) fail(path, "read error");
  return b;
}

template <class T>
T get(const Parsed& p, std::size_t at) {
  T x;
  std::memcpy(&x, p.bytes.data() + at, sizeof(T));
  if (p.swap) {
    char* c = reinterpret_cast<char*>(&x);
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(c[i], c[sizeof(T) - 1 - i]);
  }
  return x;
}

// The 256-byte HEAD block at byte h of p.bytes (GADGET-2 user guide, table 4).
void parse_head(Parsed& p, std::size_t h, const std::string& path) {
  for (int t = 0; t < 6; ++t) {
    const std::int32_t n = get<std::int32_t>(p, h + 4 * t);
    if (n < 0) fail(path, "block HEAD: npart[" + std::to_string(t) + "] is negative");
    p.npart[t] = static_cast<std::uint64_t>(n);
    p.mass[t] = get<double>(p, h + 24 + 8 * t);
    if (!std::isfinite(p.mass[t]) || p.mass[t] < 0)
      fail(path, "block HEAD: mass[" + std::to_string(t) + "] is negative or not finite");
  }
  p.time = get<double>(p, h + 72);
  p.redshift = get<double>(p, h + 80);
  p.num_files = get<std::int32_t>(p, h + 124);
  p.box = get<double>(p, h + 128);
  p.omega0 = get<double>(p, h + 136);
  p.omega_lambda = get<double>(p, h + 144);
  p.hubble_param = get<double>(p, h + 152);
  p.entropy_instead_u = get<std::int32_t>(p, h + 192);
  if (p.num_files < 1) p.num_files = 1;  // old files leave it 0
  for (int t = 0; t < 6; ++t) {
    const std::uint64_t tot =
        get<std::uint32_t>(p, h + 96 + 4 * t) +
        (static_cast<std::uint64_t>(get<std::uint32_t>(p, h + 168 + 4 * t)) << 32);
    if (tot != 0 && tot != p.npart[t] && p.num_files == 1)
      fail(path, "block HEAD: npartTotal[" + std::to_string(t) + "] = " + std::to_string(tot) +
                     " differs from npart = " + std::to_string(p.npart[t]) +
                     " in a single-file IC (fix the header)");
    if (p.num_files > 1 && tot < p.npart[t])
      fail(path, "block HEAD: npartTotal[" + std::to_string(t) + "] = " + std::to_string(tot) +
                     " is below npart = " + std::to_string(p.npart[t]) + " in a file of a " +
                     std::to_string(p.num_files) + "-file IC (fix the header)");
    p.total[t] = p.num_files > 1 ? tot : p.npart[t];
  }
  if (!std::isfinite(p.time) || !std::isfinite(p.redshift) || !std::isfinite(p.box) || p.box < 0)
    fail(path, "block HEAD: time, redshift or BoxSize is negative or not finite");
}

// Byte order and format from the first record marker (256: format 1, 8: format 2).
void detect_encoding(Parsed& p, const std::string& path) {
  const auto& b = p.bytes;
  if (b.size() < 4) fail(path, "shorter than one record marker (truncated or empty file)");
  std::uint32_t m;
  std::memcpy(&m, b.data(), 4);
  if (m == 256 || m == 8) {
    p.swap = false;
  } else if (bswap32(m) == 256 || bswap32(m) == 8) {
    p.swap = true;
    m = bswap32(m);
  } else {
    fail(path, "first record marker is neither 256 (format 1) nor 8 (format 2)");
  }
  p.format = m == 8 ? 2 : 1;
}

Parsed parse(const std::string& path) {
  Parsed p;
  p.bytes = slurp(path);
  const auto& b = p.bytes;
  detect_encoding(p, path);
  Reader r(path, b, p.swap);
  // Format 1 block names in their fixed order; MASS and U only when present.
  std::vector<std::string> order{"HEAD", "POS", "VEL", "ID", "MASS", "U"};
  std::size_t next_name = 0;
  bool header_done = false;
  while (!r.at_end()) {
    std::string name;
    if (p.format == 2) {
      const Block lab = r.record("label");
      if (lab.size != 8)
        fail(path, "label record at byte " + std::to_string(lab.offset - 4) + " has " +
                       std::to_string(lab.size) + " bytes, expected 8 (format 2)");
      name.assign(b.data() + lab.offset, 4);
      while (!name.empty() && (name.back() == ' ' || name.back() == '\0')) name.pop_back();
    } else {
      if (header_done && next_name == 4) {
        // MASS is present only if some type with particles has MassTable 0.
        bool need_mass = false;
        for (int t = 0; t < 6; ++t) need_mass = need_mass || (p.npart[t] > 0 && p.mass[t] == 0);
        if (!need_mass) ++next_name;
      }
      if (header_done && next_name == 5 && p.npart[0] == 0) ++next_name;
      name =
          next_name < order.size() ? order[next_name] : "extra block " + std::to_string(next_name);
      ++next_name;
    }
    const Block blk = r.record(name);
    if (!header_done) {
      if (name != "HEAD") fail(path, "first block is '" + name + "', expected HEAD");
      if (blk.size != 256)
        fail(path, "block HEAD has " + std::to_string(blk.size) + " bytes, expected 256");
      parse_head(p, blk.offset, path);
      header_done = true;
    }
    p.blocks.emplace_back(name, blk);
  }
  if (!header_done) fail(path, "has no HEAD block");
  return p;
}

// The HEAD block alone (no blocks): enough for counts, time and box.
Parsed parse_header_only(const std::string& path) {
  Parsed p;
  {
    // The HEAD block ends within 4 + 8 + 4 (format-2 label) + 4 + 256 + 4 bytes.
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot open '" + path + "': no such file or not readable");
    p.bytes.resize(280);
    in.read(p.bytes.data(), static_cast<std::streamsize>(p.bytes.size()));
    p.bytes.resize(static_cast<std::size_t>(in.gcount()));
  }
  detect_encoding(p, path);
  const std::size_t h = p.format == 2 ? 20 : 4;
  if (p.bytes.size() < h + 260 || get<std::uint32_t>(p, h - 4) != 256)
    fail(path, "block HEAD is shorter than 256 bytes or its record marker is not 256");
  parse_head(p, h, path);
  // Positions alone take 12 bytes a particle: a damaged count must not make
  // a reader allocate more than the file can hold.
  std::uint64_t ntot = 0;
  for (auto n : p.npart) ntot += n;
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && 12 * ntot > size)
    fail(path, "block HEAD says " + std::to_string(ntot) + " particles but the file has only " +
                   std::to_string(size) + " bytes (damaged header or truncated file)");
  return p;
}

const Block* find(const Parsed& p, const std::string& name) {
  for (const auto& [n, b] : p.blocks)
    if (n == name) return &b;
  return nullptr;
}

// Element size (4 or 8) of a block holding `count` elements of `comps` components.
std::size_t elem_size(const std::string& path, const std::string& name, const Block& b,
                      std::uint64_t count, int comps) {
  const std::uint64_t k = count * comps;
  if (k > 0 && b.size == 4 * k) return 4;
  if (k > 0 && b.size == 8 * k) return 8;
  fail(path, "block " + name + " has " + std::to_string(b.size) + " bytes, expected " +
                 std::to_string(4 * k) + " (single precision / 32-bit) or " +
                 std::to_string(8 * k) + " (double precision / 64-bit) for " +
                 std::to_string(count) + " particles");
}

double real_at(const Parsed& p, std::size_t at, std::size_t es) {
  return es == 4 ? static_cast<double>(get<float>(p, at)) : get<double>(p, at);
}

}  // namespace

bool looks_like_gadget_binary(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char c[16] = {};
  in.read(reinterpret_cast<char*>(c), 16);
  if (in.gcount() < 4) return false;
  std::uint32_t m;
  std::memcpy(&m, c, 4);
  if (m == 256 || bswap32(m) == 256) return true;
  if ((m == 8 || bswap32(m) == 8) && in.gcount() >= 8) return std::memcmp(c + 4, "HEAD", 4) == 0;
  return false;
}

FileSummary inspect_gadget_header(const std::string& path) {
  const Parsed p = parse_header_only(path);
  FileSummary f;
  f.format = "GADGET format " + std::to_string(p.format) + " binary";
  f.dimension = 3;
  f.count = p.npart;
  f.count_total = p.total;
  f.mass_table = p.mass;
  f.time = p.time;
  f.redshift = p.redshift;
  f.box_size = p.box;
  f.box_sides.fill(p.box);
  f.num_files = p.num_files;
  return f;
}

FileSummary inspect_gadget_binary(const std::string& path) {
  const Parsed p = parse(path);
  FileSummary f;
  f.format = "GADGET format " + std::to_string(p.format) + " binary (" +
             ((p.swap == (std::endian::native == std::endian::little)) ? "big" : "little") +
             "-endian)";
  f.dimension = 3;
  f.count = p.npart;
  f.count_total = p.total;
  f.mass_table = p.mass;
  f.time = p.time;
  f.redshift = p.redshift;
  f.omega0 = std::isfinite(p.omega0) ? p.omega0 : 0.0;
  f.omega_lambda = std::isfinite(p.omega_lambda) ? p.omega_lambda : 0.0;
  f.hubble_param = std::isfinite(p.hubble_param) ? p.hubble_param : 1.0;
  f.box_size = p.box;
  f.box_sides.fill(p.box);
  f.num_files = p.num_files;
  std::uint64_t ntot = 0, nmass = 0;
  for (int t = 0; t < 6; ++t) {
    ntot += p.npart[t];
    if (p.mass[t] == 0) nmass += p.npart[t];
  }
  for (const auto& [name, b] : p.blocks) {
    DatasetSummary d;
    d.group = "block";
    d.name = name;
    const std::uint64_t n = name == "U" ? p.npart[0] : name == "MASS" ? nmass : ntot;
    const int comps = (name == "POS" || name == "VEL") ? 3 : 1;
    if (name == "HEAD") {
      d.dims = {b.size};
      d.type = "bytes";
    } else if (n > 0 && (b.size == 4 * n * comps || b.size == 8 * n * comps)) {
      const bool four = b.size == 4 * n * comps;
      d.dims = comps == 3 ? std::vector<std::uint64_t>{n, 3} : std::vector<std::uint64_t>{n};
      d.type = name == "ID" ? (four ? "uint32" : "uint64") : (four ? "float32" : "float64");
    } else {
      d.dims = {b.size};
      d.type = "bytes";
    }
    f.datasets.push_back(d);
  }
  return f;
}

template <int Dim>
void read_gadget_rows(const std::string& path, const RowRange& rows,
                      const std::array<std::size_t, 6>& at, Loaded<Dim>& out) {
  if constexpr (Dim != 3) {
    throw InputError("GADGET binary file '" + path + "' is 3-dimensional but a " +
                     std::to_string(Dim) +
                     "-dimensional run was asked to read it (use a 3D set-up)");
  } else {
    bool any_rows = false;
    for (auto c : rows.count) any_rows = any_rows || c > 0;
    const Parsed p = any_rows ? parse(path) : parse_header_only(path);
    if (p.entropy_instead_u)
      fail(path,
           "block HEAD: flag_entropy_instead_u is set (the U block holds entropies); "
           "write specific internal energies instead");
    // Where each type starts in the blocks: all types in POS, VEL and ID;
    // the types without a MassTable entry in MASS.
    std::uint64_t ntot = 0, nmass = 0;
    std::array<std::uint64_t, 6> first_of{}, first_mass_of{};
    for (int t = 0; t < 6; ++t) {
      first_of[t] = ntot;
      first_mass_of[t] = nmass;
      ntot += p.npart[t];
      if (p.mass[t] == 0) nmass += p.npart[t];
      if (rows.first[t] + rows.count[t] > p.npart[t])
        fail(path, "holds " + std::to_string(p.npart[t]) + " particles of type " +
                       std::to_string(t) + ", fewer than the " +
                       std::to_string(rows.first[t] + rows.count[t]) + " asked for");
    }
    out.meta.time = p.time;
    out.meta.redshift = p.redshift;
    out.meta.omega0 = std::isfinite(p.omega0) ? p.omega0 : 0.0;
    out.meta.omega_lambda = std::isfinite(p.omega_lambda) ? p.omega_lambda : 0.0;
    out.meta.hubble_param = std::isfinite(p.hubble_param) ? p.hubble_param : 1.0;
    if (p.box > 0) out.box = Box<3>::cubic(p.box);
    if (!any_rows) return;
    // Check the block sizes against the header before reading anything.
    auto need = [&](const std::string& name) -> const Block& {
      const Block* b = find(p, name);
      if (!b) fail(path, "block " + name + " is missing (required in IC files)");
      return *b;
    };
    const Block& pos = need("POS");
    const Block& vel = need("VEL");
    const Block& ids = need("ID");
    const std::size_t es_pos = elem_size(path, "POS", pos, ntot, 3);
    const std::size_t es_vel = elem_size(path, "VEL", vel, ntot, 3);
    const std::size_t es_id = elem_size(path, "ID", ids, ntot, 1);
    const Block* mb = nmass > 0 ? &need("MASS") : nullptr;
    const std::size_t es_m = mb ? elem_size(path, "MASS", *mb, nmass, 1) : 8;
    const Block* ub = p.npart[0] > 0 ? &need("U") : nullptr;
    const std::size_t es_u = ub ? elem_size(path, "U", *ub, p.npart[0], 1) : 8;
    auto& s = out.store;
    for (int t = 0; t < 6; ++t)
      for (std::uint64_t k = 0; k < rows.count[t]; ++k) {
        const std::size_t i = at[t] + k, row = rows.first[t] + k, src = first_of[t] + row;
        for (int d = 0; d < 3; ++d) {
          s.pos[i][d] = real_at(p, pos.offset + (3 * src + d) * es_pos, es_pos);
          s.vel[i][d] = real_at(p, vel.offset + (3 * src + d) * es_vel, es_vel);
        }
        s.id[i] = es_id == 4 ? get<std::uint32_t>(p, ids.offset + 4 * src)
                             : get<std::uint64_t>(p, ids.offset + 8 * src);
        s.type[i] = t == 0   ? ParticleType::Gas
                    : t == 4 ? ParticleType::Star
                             : ParticleType::Collisionless;
        s.mass[i] = p.mass[t] > 0 ? p.mass[t]
                                  : real_at(p, mb->offset + es_m * (first_mass_of[t] + row), es_m);
        if (t == 0) s.u[i] = real_at(p, ub->offset + es_u * row, es_u);
      }
  }
}

template <int Dim>
Loaded<Dim> read_gadget_binary(const std::string& path) {
  const FileSummary f = inspect_gadget_header(path);
  Loaded<Dim> out;
  const RowRange rows{{}, f.count};
  std::array<std::size_t, 6> at{};
  std::size_t total = 0;
  for (int t = 0; t < 6; ++t) at[t] = total, total += f.count[t];
  out.store.resize(total, detail::groups_for_counts(f.count));
  detail::zero_fields(out.store);
  read_gadget_rows(path, rows, at, out);
  validate_particles(out.store, "GADGET binary file '" + path + "'");
  if (out.box.periodic)
    for (auto& x : out.store.pos) x = out.box.wrap(x);
  return out;
}

#define VIRIAL_INSTANTIATE(D)                                            \
  template Loaded<D> read_gadget_binary<D>(const std::string&);          \
  template void read_gadget_rows<D>(const std::string&, const RowRange&, \
                                    const std::array<std::size_t, 6>&, Loaded<D>&);
VIRIAL_FOR_EACH_DIM(VIRIAL_INSTANTIATE)
#undef VIRIAL_INSTANTIATE

}  // namespace virial::io
