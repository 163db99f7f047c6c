// The gas velocities out of a 1D / 2D run's dimensions (the columns d >= Dim
// of PartType0/Velocities): kept from the IC file by a run with [mhd], whose
// magnetic stress is the one force out of the plane (so with B = 0 they stay
// as given), and dropped with a warning by a run without it.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "../cli_fixture.hpp"
#include "io/hdf5_util.hpp"
#include "io/snapshot.hpp"

namespace virial::driver {
namespace {

#define EXPECT_HAS(msg, part) EXPECT_NE((msg).find(part), std::string::npos) << (msg)

class OutOfPlaneVelocities : public cli_test::CliTest {
 protected:
  OutOfPlaneVelocities() : CliTest("") {}
  void SetUp() override {
    CliTest::SetUp();
    if (IsSkipped()) return;
    std::string out;
    ASSERT_EQ(run("ic uniform --dim 2 --n 256 -o " + path("plane.h5"), out), 0) << out;
    // The same gas with v_z = 0.3 + 1e-3 i: a file without a field.
    io::Loaded<2> ic = io::read_particles<2>(path("plane.h5"));
    ASSERT_TRUE(ic.store.holds(FieldGroup::OutOfPlane));
    for (std::size_t i = 0; i < ic.store.size(); ++i) ic.store.vel_out[i][2] = 0.3 + 1e-3 * i;
    io::write_snapshot(path("ic.h5"), ic.store, ic.box, ic.meta);
  }
  int run_with(const std::string& extra, std::string& out) {
    std::ofstream(path("p.toml")) << "[ic]\nfile = \"ic.h5\"\n[time]\nt_end = 0.002\n"
                                  << "[gravity]\nenabled = false\n[output]\ninterval = 0.002\n"
                                  << extra;
    return run("run " + path("p.toml") + " --out " + path("out") + " --overwrite", out);
  }
  //! v_z of the last snapshot's gas, in file order.
  std::vector<double> final_vz() const {
    io::h5::QuietErrors q;
    io::h5::Handle f = io::h5::open_readonly(path("out/snapshot_0001.h5"));
    const io::h5::DatasetInfo di = io::h5::dataset_info(f.get(), "/PartType0/Velocities");
    std::vector<double> v(di.dims[0] * 3);
    io::h5::read_dataset(f.get(), "/PartType0/Velocities", H5T_NATIVE_DOUBLE, v.data());
    std::vector<double> vz;
    for (std::size_t k = 0; k < di.dims[0]; ++k) vz.push_back(v[3 * k + 2]);
    return vz;
  }
};

// With [mhd] and no field v_z feels no force: every particle ends with the
// v_z it started with, exactly (the run dropped it to 0 before the readers
// held the velocities out of the plane for any 1D / 2D gas).
TEST_F(OutOfPlaneVelocities, KeptByAnMhdRun) {
  std::string out;
  ASSERT_EQ(run_with("[mhd]\nenabled = true\n", out), 0) << out;
  EXPECT_EQ(out.find("Velocities column 3"), std::string::npos) << out;
  const io::Loaded<2> ic = io::read_particles<2>(path("ic.h5"));
  const io::Loaded<2> end = io::read_particles<2>(path("out/snapshot_0001.h5"));
  ASSERT_EQ(end.store.size(), ic.store.size());
  std::map<std::uint64_t, double> vz0;
  for (std::size_t i = 0; i < ic.store.size(); ++i) vz0[ic.store.id[i]] = ic.store.vel_out[i][2];
  for (std::size_t i = 0; i < end.store.size(); ++i)
    EXPECT_EQ(end.store.vel_out[i][2], vz0.at(end.store.id[i])) << "ID " << end.store.id[i];
}

// Without [mhd] the run says that it ignores them and writes 0.
TEST_F(OutOfPlaneVelocities, DroppedWithAWarningWithoutMhd) {
  std::string out;
  ASSERT_EQ(run_with("", out), 0) << out;
  EXPECT_HAS(out, "virial: warning: the IC file");
  EXPECT_HAS(out, "PartType0/Velocities column 3 (v_z), max |v| = 0.555");
  EXPECT_HAS(out, "enable [mhd] or set them to 0 in the file");
  for (const double vz : final_vz()) EXPECT_EQ(vz, 0.0);
}

}  // namespace
}  // namespace virial::driver
