//! Writer of the fof_tab-style group catalogue.
#include "halo/group_file.hpp"

#include <cstdint>

#include "io/hdf5_util.hpp"

namespace virial::halo {
namespace {

namespace h5 = io::h5;

void write_vectors(hid_t g, const std::string& name, const std::vector<Group>& groups,
                   Vec<3> Group::*member) {
  std::vector<double> buf;
  for (const Group& G : groups)
    for (int d = 0; d < 3; ++d) buf.push_back((G.*member)[d]);
  h5::write_dataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {groups.size(), 3}, buf.data());
}

void write_scalars(hid_t g, const std::string& name, const std::vector<Group>& groups,
                   double Group::*member) {
  std::vector<double> buf;
  for (const Group& G : groups) buf.push_back(G.*member);
  h5::write_dataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {groups.size()}, buf.data());
}

void write_all(hid_t file, const CatalogueHeader& h, const std::vector<Group>& groups) {
  std::uint64_t nids = 0;
  for (const Group& G : groups) nids += G.ids.size();
  {
    h5::Handle hdr = h5::create_group(file, "Header");
    const auto ng = static_cast<std::int64_t>(groups.size());
    h5::write_attr(hdr.get(), "Ngroups", ng);
    h5::write_attr(hdr.get(), "Ngroups_ThisFile", ng);
    h5::write_attr(hdr.get(), "Ngroups_Total", ng);
    h5::write_attr(hdr.get(), "Nids_ThisFile", static_cast<std::int64_t>(nids));
    h5::write_attr(hdr.get(), "Nids_Total", static_cast<std::int64_t>(nids));
    h5::write_attr(hdr.get(), "NumFiles", std::int64_t{1});
    h5::write_attr(hdr.get(), "Time", h.time);
    h5::write_attr(hdr.get(), "Redshift", h.redshift);
    h5::write_attr(hdr.get(), "BoxSize", h.box_size);
    h5::write_attr(hdr.get(), "Omega0", h.omega0);
    h5::write_attr(hdr.get(), "OmegaLambda", h.omega_lambda);
    h5::write_attr(hdr.get(), "HubbleParam", h.hubble_param);
    h5::write_attr(hdr.get(), "LinkingLength", h.linking_length);
  }
  {
    h5::Handle u = h5::create_group(file, "Units");
    h5::write_attr(u.get(), "Unit length in cgs (U_L)", h.units.length_in_cm);
    h5::write_attr(u.get(), "Unit mass in cgs (U_M)", h.units.mass_in_g);
    h5::write_attr(u.get(), "Unit time in cgs (U_t)", h.units.time_in_s());
  }
  h5::Handle g = h5::create_group(file, "Group");
  std::vector<std::uint32_t> len;
  std::vector<std::uint64_t> offset, ids;
  for (const Group& G : groups) {
    len.push_back(G.len);
    offset.push_back(ids.size());
    ids.insert(ids.end(), G.ids.begin(), G.ids.end());
  }
  h5::write_dataset(g.get(), "GroupLen", H5T_STD_U32LE, H5T_NATIVE_UINT32, {groups.size()},
                    len.data());
  h5::write_dataset(g.get(), "GroupOffset", H5T_STD_U64LE, H5T_NATIVE_UINT64, {groups.size()},
                    offset.data());
  write_scalars(g.get(), "GroupMass", groups, &Group::mass);
  write_vectors(g.get(), "GroupPos", groups, &Group::pos);
  write_vectors(g.get(), "GroupVel", groups, &Group::vel);
  write_vectors(g.get(), "GroupCentre", groups, &Group::centre);
  if (h.spherical_overdensity) {
    write_scalars(g.get(), "Group_M_Crit200", groups, &Group::m200);
    write_scalars(g.get(), "Group_R_Crit200", groups, &Group::r200);
  }
  h5::Handle i = h5::create_group(file, "IDs");
  h5::write_dataset(i.get(), "ID", H5T_STD_U64LE, H5T_NATIVE_UINT64, {ids.size()}, ids.data());
}

}  // namespace

void write_catalogue(const std::string& path, const CatalogueHeader& header,
                     const std::vector<Group>& groups) {
  h5::write_file_atomically(path, "group catalogue",
                            [&](hid_t file) { write_all(file, header, groups); });
}

}  // namespace virial::halo
