// Soil beds (soil_bed.hpp): a narrow test bin settles in test time to a bulk density and
// porosity in the band of random sphere packings with no sphere lost; every sphere lies in the
// bin below the surface; a saved bed (its lost count included) loads back identical; the cache
// generates once and then loads; a bin smaller than its particles and a bed file of another
// version are refused, and so are truncated, corrupt and foreign bed files, a damaged cached
// one included; two processes saving one bed file at once both succeed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "virtual_planter/dem/dem_error.hpp"
#include "virtual_planter/dem/soil_bed.hpp"

#include "temp_files.hpp"

using vp::dem::BedParameters;
using vp::dem::SoilBed;
using vp::dem::Vec3;

namespace {

vp::dem::MaterialTable soil() {
  vp::dem::MaterialTable t;
  vp::dem::Material m{"soil", 2600.0, 0.0, 1e6, 0.3};
  m.youngs_modulus = 2.6e6;
  t.add_material(m);
  vp::dem::MaterialPair p;
  p.restitution = 0.3;
  p.static_friction = 0.5;
  p.rolling_friction = 0.1;
  t.set_pair(0, 0, p);
  return t;
}

BedParameters narrow_bin() {
  BedParameters p;
  p.length = 0.08;
  p.width = 0.03;
  p.depth = 0.025;
  p.size = {0.002, 0.1};
  p.seed = 9;
  p.settle_time = 0.15;
  p.relax_time = 0.02;
  return p;
}

}  // namespace

TEST(SoilBed, NarrowBinSettlesToARandomPacking) {
  const BedParameters p = narrow_bin();
  std::vector<std::string> progress;
  const SoilBed bed =
      vp::dem::generate_bed(soil(), p, [&](const std::string& s) { progress.push_back(s); });
  ASSERT_GT(bed.position.size(), 300u);
  EXPECT_FALSE(progress.empty());
  EXPECT_EQ(bed.lost_particles, 0);  // a sound bed: no sphere left the bin while it settled
  double solid = 0.0;
  for (std::size_t i = 0; i < bed.position.size(); ++i) {
    const Vec3& x = bed.position[i];
    const double r = bed.radius[i];
    EXPECT_LE(x.z(), 0.0);
    EXPECT_GE(x.z() - r, -p.depth - 1e-4);
    EXPECT_GE(x.x() - r, -1e-4);
    EXPECT_LE(x.x() + r, p.length + 1e-4);
    EXPECT_LE(std::abs(x.y()) + r, 0.5 * p.width + 1e-4);
    solid += 4.0 / 3.0 * M_PI * r * r * r;
  }
  const double volume = p.length * p.width * p.depth;
  EXPECT_NEAR(bed.porosity, 1.0 - solid / volume, 1e-12);
  EXPECT_NEAR(bed.bulk_density, 2600.0 * (1.0 - bed.porosity), 1e-9);
  // Random packings of spheres: porosity 0.36 (close) to 0.45 (loose); near walls and a cut,
  // rough surface add some: the stated band is [0.36, 0.55].
  EXPECT_GT(bed.porosity, 0.36);
  EXPECT_LT(bed.porosity, 0.55);
}

TEST(SoilBed, SaveLoadAndCache) {
  const std::string dir = vp::test::temp_dir("beds");
  BedParameters p = narrow_bin();
  p.settle_time = 0.05;
  p.relax_time = 0.0;
  int generated = 0;
  auto count = [&](const std::string& s) { generated += s.rfind("settling", 0) == 0; };
  const SoilBed a = vp::dem::cached_bed(dir, soil(), p, count);
  const int after_first = generated;
  EXPECT_GT(after_first, 0);
  const SoilBed b = vp::dem::cached_bed(dir, soil(), p, count);
  EXPECT_EQ(generated, after_first);  // loaded, not generated again
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.porosity, b.porosity);
  EXPECT_EQ(b.material.name, "soil");
  // Another parameter, another file.
  p.seed = 10;
  EXPECT_NE(vp::dem::bed_cache_key(soil(), p), vp::dem::bed_cache_key(soil(), narrow_bin()));

  const std::string path = dir + "/copy.vpbed";
  SoilBed lossy = a;
  lossy.lost_particles = 3;  // the lost count travels with the bed
  vp::dem::save_bed(path, lossy);
  const SoilBed c = vp::dem::load_bed(path);
  EXPECT_EQ(a.position, c.position);
  EXPECT_EQ(a.bulk_density, c.bulk_density);
  EXPECT_EQ(c.lost_particles, 3);
  // Another version of the format is refused.
  std::stringstream bytes;
  bytes << std::ifstream(path, std::ios::binary).rdbuf();
  std::string data = bytes.str();
  data[8] = 7;
  std::ofstream(path, std::ios::binary) << data;
  try {
    vp::dem::load_bed(path);
    ADD_FAILURE() << "accepted a bed file of another version";
  } catch (const vp::dem::DemError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": bed file format version 7, this program reads version 2");
  }
  std::filesystem::remove_all(dir);
}

// Runs of a sweep started at once fill one bed cache with the same bed: two processes saving
// one path over and over both succeed, and the file is whole (a shared temporary made one of
// them fail to rename, or remove the other's).
TEST(SoilBed, TwoProcessesSavingOneBedAtOnceBothSucceed) {
  const std::string path = vp::test::temp_dir("beds") + "/shared.vpbed";
  SoilBed bed;
  bed.params = narrow_bin();
  bed.material = soil().material(0);
  for (int k = 0; k < 2000; ++k) {
    bed.position.push_back(Vec3(1e-4 * k, 0.0, -0.01));
    bed.radius.push_back(0.002);
  }
  auto save_often = [&] {
    int failed = 0;
    for (int n = 0; n < 100; ++n) try {
        vp::dem::save_bed(path, bed);
      } catch (const vp::dem::DemError&) {
        ++failed;
      }
    return failed;
  };
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(save_often() == 0 ? 0 : 1);
  const int failed = save_often();
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_EQ(failed, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the other process failed";
  EXPECT_EQ(vp::dem::load_bed(path).position, bed.position);
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    EXPECT_EQ(e.path().string(), path);  // no temporary left behind
}

TEST(SoilBed, BinSmallerThanItsParticlesIsRefused) {
  BedParameters p = narrow_bin();
  p.width = 0.006;  // less than two diameters of 4.4 mm
  try {
    vp::dem::generate_bed(soil(), p);
    ADD_FAILURE() << "accepted";
  } catch (const vp::dem::DemError& e) {
    EXPECT_NE(std::string(e.what()).find("smaller than its particles"), std::string::npos)
        << e.what();
  }
}

namespace {

std::string load_error(const std::string& path) {
  try {
    vp::dem::load_bed(path);
  } catch (const vp::dem::DemError& e) {
    return e.what();
  }
  return "accepted";
}

std::string bytes_of(const std::string& path) {
  std::stringstream bytes;
  bytes << std::ifstream(path, std::ios::binary).rdbuf();
  return bytes.str();
}

void write_bytes(const std::string& path, const std::string& data) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << data;
}

}  // namespace

// A truncated, extended, bit-flipped, foreign or missing bed file is refused with the file and
// the reason; a damaged file in the cache is not made again silently either: the error says it
// is the cache's and that deleting it makes the bed again (nothing is generated).
TEST(SoilBed, DamagedBedFilesAreRefusedByName) {
  const std::string dir = vp::test::temp_dir("beds") + "/damaged";
  std::filesystem::create_directories(dir);
  SoilBed bed;  // a small hand-made bed: no settling needed for the file checks
  bed.params = narrow_bin();
  bed.material = soil().material(0);
  for (int k = 0; k < 50; ++k) {
    bed.position.push_back(Vec3(0.002 * k, 0.0, -0.01));
    bed.radius.push_back(0.002);
  }
  const std::string path = dir + "/bed.vpbed", bad = dir + "/bad.vpbed";
  vp::dem::save_bed(path, bed);
  const std::string good = bytes_of(path);
  EXPECT_EQ(vp::dem::load_bed(path).position, bed.position);

  write_bytes(bad, good.substr(0, good.size() / 2));
  EXPECT_EQ(load_error(bad).rfind(bad + ": bed file is truncated or has trailing bytes (", 0), 0u)
      << load_error(bad);
  write_bytes(bad, good + "xyz");
  EXPECT_NE(load_error(bad).find("truncated or has trailing bytes"), std::string::npos);
  std::string flipped = good;
  flipped[good.size() - 200] ^= 0x01;  // a sphere's radius
  write_bytes(bad, flipped);
  EXPECT_EQ(load_error(bad), bad + ": bed file is corrupt (checksum mismatch)");
  write_bytes(bad, good.substr(0, 10));
  EXPECT_EQ(load_error(bad), bad + ": not a virtual_planter bed file (wrong file type)");
  write_bytes(bad, "");
  EXPECT_EQ(load_error(bad), bad + ": not a virtual_planter bed file (wrong file type)");
  EXPECT_EQ(load_error(dir + "/none.vpbed"),
            dir + "/none.vpbed: cannot open the bed file (missing or unreadable)");

  const vp::dem::MaterialTable materials = soil();
  const std::string cached =
      dir + "/bed_" + vp::dem::bed_cache_key(materials, narrow_bin()) + ".vpbed";
  write_bytes(cached, flipped);
  int generated = 0;
  try {
    vp::dem::cached_bed(dir, materials, narrow_bin(),
                        [&](const std::string& s) { generated += s.rfind("settling", 0) == 0; });
    ADD_FAILURE() << "a damaged cached bed was accepted";
  } catch (const vp::dem::DemError& e) {
    EXPECT_EQ(std::string(e.what()),
              cached +
                  ": bed file is corrupt (checksum mismatch); it is a cached bed: delete it and "
                  "the bed is made again");
  }
  EXPECT_EQ(generated, 0);
  std::filesystem::remove_all(dir);
}
