// Files must be readable by other tools: h5py (Debian's /usr/bin/python3) opens one
// and checks shapes, values, units and string attributes.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "dilatant/io/frame.hpp"
#include "dilatant/io/frame_writer.hpp"
#include "io_test_support.hpp"

namespace dilatant::io::test {
namespace {

constexpr const char* python = "/usr/bin/python3";

TEST(H5pyCompat, H5pyReadsFrames) {
  if (!std::filesystem::exists(python) ||
      std::system((std::string(python) + " -c 'import h5py' >/dev/null 2>&1").c_str()) != 0) {
    GTEST_SKIP() << "no /usr/bin/python3 with h5py";
  }
  ScratchDir dir;
  const std::string path = dir.file("frames.h5");
  {
    FrameWriter writer(path, sample_metadata());
    writer.append(sample_frame(7, 12, 4, 2));
  }
  const Frame expected = sample_frame(7, 12, 4, 2);
  const std::string script = dir.file("check.py");
  std::ofstream(script) << "import sys, h5py, numpy as np\n"
                           "f = h5py.File(sys.argv[1], 'r')\n"
                           "assert f.attrs['scenario'] == 'shear_cell', f.attrs['scenario']\n"
                           "assert int(f.attrs['format_version']) == 1\n"
                           "assert list(f['domain'].attrs['periodic']) == [1, 1, 0]\n"
                           "g = f['frames/0000000007']\n"
                           "assert int(g.attrs['step']) == 7\n"
                           "p = g['position'][...]\n"
                           "assert p.shape == (12, 3) and p.dtype == np.float64\n"
                           "assert g['position'].attrs['units'] == 'm'\n"
                           "assert g['position'].compression == 'gzip'\n"
                           "assert g['contact_ids'].shape == (4, 2)\n"
                           "assert g['group'].dtype == np.uint8\n"
                           "print(repr(float(p[11, 0])))\n";
  const std::string out = dir.file("out.txt");
  ASSERT_EQ(std::system((std::string(python) + " " + script + " " + path + " > " + out).c_str()), 0);
  double value = 0.0;
  std::ifstream(out) >> value;
  EXPECT_EQ(value, expected.position[11][0]);  // repr round-trips doubles exactly
}

}  // namespace
}  // namespace dilatant::io::test
