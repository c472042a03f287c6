// The readers' refusals of the inputs that the fuzz test (tests/test_fuzz_readers.cc) and
// `graindamp check` found accepted, crashing, or refused with a broken message, each in its
// smallest form: refused with a message that names the parameter or the file and what is
// expected, or, where the input is sound, read.
#include "src/base/errors.h"
#include "src/base/parameters.h"
#include "src/coupling/scene.h"
#include "src/coupling/scene_validation.h"
#include "src/io/frequency_response_file.h"

#include "tests/scratch.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

using namespace graindamp;
using graindamp::testing::scratch_path;

namespace
{
  std::string
  write(const std::string &name, const std::string &text)
  {
    const std::string path = scratch_path(name);
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // The message of the InputError that `read` throws, or "accepted".
  template <typename Read>
  std::string
  refusal(Read read)
  {
    try
      {
        read();
      }
    catch (const InputError &e)
      {
        return e.what();
      }
    return "accepted";
  }

  void
  expect_refusal(const std::string &message, const std::vector<std::string> &parts)
  {
    EXPECT_NE(message.find("expected"), std::string::npos) << message;
    for (const auto &part : parts)
      EXPECT_NE(message.find(part), std::string::npos) << part << " in: " << message;
  }

  const std::string rigid_backend = "Backend/Type=rigid";
} // namespace

TEST(ReaderRefusals, AControlCharacterInTheInputIsShownAndDoesNotCutTheMessage)
{
  // A NUL ended the message where the C string ends: "... Plate/Thickness = '0.0".
  const std::string scene =
    write("nul.prm", "subsection Plate\n  set Thickness = 0.0" + std::string(1, '\0') + "1\nend\n");
  expect_refusal(refusal([&] { Scene::load(scene); }),
                 {"Plate/Thickness = '0.0\\x001' is not accepted", "a number in (0, 1] (m)"});
}

TEST(ReaderRefusals, AMegabyteValueIsShownAsAnExcerpt)
{
  const std::string scene =
    write("long.prm",
          "subsection Plate\n  set Thickness = " + std::string(1 << 20, '9') + "\nend\n");
  const std::string message = refusal([&] { Scene::load(scene); });
  expect_refusal(message, {"Plate/Thickness", "... (1048576 bytes)"});
  EXPECT_LT(message.size(), 1000u);
}

TEST(ReaderRefusals, APlateOrAParticleWithoutStiffnessOrMass)
{
  // Each value in its range, yet h^3 (or r^3) is 0 in double: the steps would divide by 0.
  expect_refusal(refusal([] { Scene::load("", {"Plate/Thickness=1e-300"}); }),
                 {"Plate/Thickness = '1e-300'", "flexural rigidity", "(here 0 N m"});
  expect_refusal(refusal([] { Scene::load("", {"Particles/Radius=1e-110"}); }),
                 {"Particles/Radius = '1e-110'", "mass 4/3 pi r^3 rho", "(here 0 kg"});
  // E = 1e308 made D infinite (with nu near -1); moduli are now at most 1e13 Pa.
  expect_refusal(refusal([] { Scene::load("", {"Plate/Young's modulus=1e308"}); }),
                 {"Plate/Young's modulus = '1e308'", "a number in (0, 1e+13] (Pa)"});
  EXPECT_EQ(refusal([] {
              Scene::load("", {"Plate/Thickness=1e-4", "Particles/Radius=1e-5"});
            }),
            "accepted");
}

TEST(ReaderRefusals, JsonNestedAMillionDeepIsRefusedNotAStackOverflow)
{
  const std::string scene = write("deep.json", std::string(1 << 20, '['));
  expect_refusal(refusal([&] { Scene::load(scene); }),
                 {"scene file = '" + scene + "'", "nested at most 64 deep"});
  // Brackets inside strings do not count.
  const std::string quoted =
    write("quoted.json", "{\"Output\": {\"Directory\": \"" + std::string(100, '[') + "\"}}");
  EXPECT_EQ(refusal([&] { Scene::load(quoted); }), "accepted");
}

TEST(ReaderRefusals, AFolderIsNotAnEmptyScene)
{
  // `graindamp check /tmp` accepted the defaults: reading a folder gives no lines.
  expect_refusal(refusal([] { Scene::load(graindamp::testing::scratch_folder().string()); }),
                 {"scene file", "(this is a folder)"});
}

TEST(ReaderRefusals, TheLastLineIsReadEvenIfItIsContinued)
{
  // A statement continued on the file's last line was dropped without a word.
  const std::string scene = write("continued.prm", "set Plate/Thickness = 0.5 \\\n");
  EXPECT_EQ(Scene::load(scene).plate.thickness_m, 0.5);
  const std::string ended =
    write("continued_end.prm", "subsection Plate\n  set Thickness = \\\n0.02\nend \\\n");
  EXPECT_EQ(Scene::load(ended).plate.thickness_m, 0.02);
}

TEST(ReaderRefusals, ASubsectionWithoutAName)
{
  const std::string scene = write("unnamed.prm", "subsection\nend\n");
  expect_refusal(refusal([&] { Scene::load(scene); }),
                 {"subsection = '' is not accepted", "a declared subsection of the top level"});
}

TEST(ReaderRefusals, AByteOrderMarkIsSkipped)
{
  // Editors and spreadsheets write one; it made the first line unreadable.
  const std::string bom = "\xEF\xBB\xBF";
  const std::string prm = write("bom.prm", bom + "subsection Plate\n  set Thickness = 0.02\nend\n");
  EXPECT_EQ(Scene::load(prm).plate.thickness_m, 0.02);
  const std::string json = write("bom.json", bom + "{\"Plate\": {\"Thickness\": \"0.02\"}}");
  EXPECT_EQ(Scene::load(json).plate.thickness_m, 0.02);
}

TEST(ReaderRefusals, AnExcitationRecordOfNonFiniteOrOutOfRangeNumbers)
{
  // NaN and infinities were read as numbers; the record's impulse became NaN.
  const auto record =
    [](const std::string &name, const std::string &rows, const std::string &scaled = "false") {
      const std::string file = write(name, "time_s,force_N\n" + rows);
      return refusal([&] {
        Scene::load("", {"Excitation/Shape=" + file, "Excitation/Scale to peak force=" + scaled});
      });
    };
  expect_refusal(record("nan.csv", "0,0\n1e-4,nan\n2e-4,0\n"),
                 {"Excitation/Shape", "finite numbers", "line 3 is '1e-4,nan'"});
  expect_refusal(record("inf.csv", "0,0\n1e-4,5\ninf,0\n"), {"line 4 is 'inf,0'"});
  // A time before 0 put the record's impulse before t = 0 into the first step.
  expect_refusal(record("early.csv", "-1,0\n1e-4,5\n2e-4,0\n"),
                 {"times are in [0, 10000] s and increase", "(data row 1 is -1 s, 0 N)"});
  // Forces whose impulse overflows, unless they are scaled to the peak force.
  expect_refusal(record("huge.csv", "0,1e308\n1,1e308\n"), {"forces are in [-1e+09, 1e+09] N"});
  EXPECT_EQ(record("scaled.csv", "0,1e308\n1e-4,1e308\n", "true"), "accepted");
  EXPECT_EQ(Scene::load("",
                        {"Excitation/Shape=" + write("tiny.csv", "0,1e-300\n1e-4,-1e-300\n"),
                         "Excitation/Scale to peak force=true"})
              .excitation.peak_force_N(),
            100);
}

TEST(ReaderRefusals, AParticleArrangementOfNonFiniteNumbersOrAFolder)
{
  const auto arrangement = [](const std::string &file) {
    return refusal([&] {
      validate_scene("", {"Particles/Count=0", "Particles/Arrangement=" + file, rigid_backend});
    });
  };
  expect_refusal(arrangement(write("inf.csv", "x_m,y_m,z_m\n0.25,0.25,inf\n")),
                 {"Particles/Arrangement", "finite numbers", "line 2 is '0.25,0.25,inf'"});
  expect_refusal(arrangement(graindamp::testing::scratch_folder().string()),
                 {"(this is a folder)"});
  // Without a container, no higher than the tallest one: z = 1e300 m was accepted.
  const std::string high = write("high.csv", "x_m,y_m,z_m\n0.25,0.25,1e300\n");
  expect_refusal(refusal([&] {
                   validate_scene("",
                                  {"Particles/Count=0",
                                   "Particles/Arrangement=" + high,
                                   "Container/Height=0"});
                 }),
                 {"above the plate", "z in [0.009, 100.001]", "is at (0.25, 0.25, 1e+300) m"});
  EXPECT_EQ(arrangement(write("bom.csv", "\xEF\xBB\xBFx_m,y_m,z_m\n0.25,0.25,0.02\n")), "accepted");
}

TEST(ReaderRefusals, AMeasuredAccelerancesNonFiniteNumbers)
{
  const auto curves = [](const std::string &name, const std::string &text) {
    return refusal([&] { read_frequency_responses(write(name, text), "OTHER"); });
  };
  const std::string header = "frequency_Hz,a_dB,force_mag_N_s\n";
  expect_refusal(curves("nan.csv", header + "1,0,1\n2,nan,1\n3,0,1\n"),
                 {"OTHER", "numbers (not NaN)", "line 3, column 2 is 'nan'"});
  expect_refusal(curves("inf_f.csv", header + "1,0,1\n2,0,1\ninf,0,1\n"),
                 {"finite frequencies", "entry 3 is inf Hz"});
  // 10^(7000 / 20) and 1e308 g overflow; +inf dB is no magnitude.
  expect_refusal(curves("loud.csv", header + "1,0,1\n2,7000,1\n3,0,1\n"),
                 {"finite magnitudes", "entry 2 is inf"});
  expect_refusal(curves("g.csv", "frequency_Hz,a_mag_g_N\n1,1\n2,1e308\n3,1\n"),
                 {"finite magnitudes", "entry 2 is inf"});
  expect_refusal(curves("phase.csv",
                        "frequency_Hz,a_mag_m_s2_N,a_phase_rad\n1,1,0\n2,1,-inf\n3,1,0\n"),
                 {"finite phases", "entry 2"});
  expect_refusal(curves("force.csv", header + "1,0,1\n2,0,-1\n3,0,1\n"),
                 {"finite force_mag_N_s values of 0 or more", "entry 2 is -1"});
  // -inf dB is a magnitude of 0, as graindamp writes it at 0 Hz.
  EXPECT_EQ(curves("zero.csv", header + "0,-inf,1\n2,0,1\n3,0,1\n"), "accepted");
  EXPECT_EQ(curves("bom.csv", "\xEF\xBB\xBF" + header + "1,0,1\n2,0,1\n3,0,1\n"), "accepted");
}

namespace
{
  // A dataset 58 of 3 points, real single precision on even frequencies, with the numerator's
  // kind and the abscissa's start and step as given (records 1 to 12).
  std::string
  uff58(const std::string &points,
        const int          kind,
        const std::string &start,
        const std::string &step)
  {
    return "    -1\n    58\nmeasured\nNONE\nNONE\nNONE\nNONE\n"
           "    4         1    1         0       NONE         3   3       NONE         1   3\n"
           "         2" +
           points + "         1" + start + step +
           "  0.00000e+00\n"
           "        18    0    0    0 Frequency            Hz                  \n"
           "        " +
           std::to_string(kind) +
           "    0    0    0 Response                                 \n"
           "        13    0    0    0 Force                N                   \n"
           "         0    0    0    0 NONE                 NONE                \n"
           "  1.00000e+00  1.00000e+00  1.00000e+00\n"
           "    -1\n";
  }
} // namespace

TEST(ReaderRefusals, AUff58DatasetWithOutOfRangeFieldsOrAnInfiniteAccelerance)
{
  const auto curves = [](const std::string &text) {
    return refusal([&] { read_frequency_responses(write("measured.uff", text), "OTHER"); });
  };
  EXPECT_EQ(curves(uff58("         3", 12, "  1.00000e+01", "  1.00000e+01")), "accepted");
  // 5555555555 points: the conversion to int was undefined; the count is named.
  expect_refusal(curves(uff58("5555555555", 12, "  1.00000e+01", "  1.00000e+01")),
                 {"2147483647 data points"});
  // A receptance at 1e200 Hz: -omega^2 overflows.
  expect_refusal(curves(uff58("         3", 8, "  1.0000e+200", "  1.0000e+200")),
                 {"finite accelerances", "entry 1, at 1e+200 Hz"});
  // Frequencies that overflow on the way: 1e308 + 2 x 1e308.
  expect_refusal(curves(uff58("         3", 12, "  1.0000e+308", "  1.0000e+308")),
                 {"finite frequencies"});
}

TEST(ReaderRefusals, ASetWithoutAName)
{
  // The message began " = '0.5' is not accepted", naming nothing.
  expect_refusal(refusal([] { Scene::load(write("nameless.prm", "set = 0.5\n")); }),
                 {"nameless.prm:1: parameter name = '' is not accepted",
                  "a declared parameter; '' is not one. Top level has: subsection Plate"});
  expect_refusal(refusal([] { Scene::load(write("nameless.json", "{\"\": \"0.5\"}")); }),
                 {"parameter name = ''"});
  expect_refusal(refusal([] { Scene::load(write("unnamed.json", "{\"Plate\": {\"\": \"1\"}}")); }),
                 {"parameter name = 'Plate/' is not accepted", "Plate has: Length x"});
}
