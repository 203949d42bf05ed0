#include "lammps_fixture.h"

#include "atom_vec_spherocyl.h"
#include "exceptions.h"
#include "input.h"
#include "modify.h"
#include "compute.h"
#include "variable.h"
#include "error.h"
#include "fix.h"
#include "utils.h"
#include "spherocyl_math.h"
#include <cstring>

#include <mpi.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

using namespace LAMMPS_NS;

namespace SpherocylTest {

static bool verbose()
{
  const char *v = std::getenv("SPHEROCYL_TEST_VERBOSE");
  return v && v[0] == '1';
}

Lammps::Lammps()
{
  std::vector<const char *> args = {"spherocyl_test", "-nocite"};
  if (!verbose()) {
    args.insert(args.end(), {"-log", "none", "-screen", "none"});
  }
  lmp_ = new LAMMPS(args.size(), const_cast<char **>(args.data()), MPI_COMM_WORLD);
}

Lammps::~Lammps()
{
  delete lmp_;
}

void Lammps::cmd(const std::string &line)
{
  lmp_->input->one(line);
}

void Lammps::cmds(const std::vector<std::string> &lines)
{
  for (const auto &line : lines) cmd(line);
}

void Lammps::file(const std::string &path)
{
  lmp_->input->file(path.c_str());
}

std::string Lammps::error_of(const std::string &line)
{
  return error_of(std::vector<std::string>{line});
}

std::string Lammps::error_of(const std::vector<std::string> &lines)
{
  try {
    for (const auto &line : lines) cmd(line);
  } catch (LAMMPSAbortException &e) {
    return e.what();
  } catch (LAMMPSException &e) {
    return e.what();
  }
  return "";
}

double Lammps::thermo(const std::string &keyword)
{
  return lmp_->input->variable->compute_equal(keyword);
}

double Lammps::variable(const std::string &name)
{
  return lmp_->input->variable->compute_equal("v_" + name);
}

double Lammps::compute_scalar(const std::string &id)
{
  Compute *c = lmp_->modify->get_compute_by_id(id);
  if (!c) throw std::runtime_error("no compute " + id);
  return c->compute_scalar();
}

int Lammps::index_of(int tag)
{
  for (int i = 0; i < atom()->nlocal; i++)
    if (atom()->tag[i] == tag) return i;
  return -1;
}

double *Lammps::length()
{
  auto avec = AtomVecSpherocyl::of(atom());
  return avec ? avec->length : nullptr;
}

double **Lammps::fincham_half()
{
  auto avec = AtomVecSpherocyl::of(atom());
  return avec ? avec->fincham_half : nullptr;
}

double **Lammps::fincham_full()
{
  auto avec = AtomVecSpherocyl::of(atom());
  return avec ? avec->fincham_full : nullptr;
}

std::map<int, AtomState> snapshot(Lammps &l)
{
  std::map<int, AtomState> out;
  Atom *a = l.atom();
  double *len = l.length();
  for (int i = 0; i < a->nlocal; i++) {
    AtomState s{};
    for (int k = 0; k < 3; k++) {
      s.x[k] = a->x[i][k];
      s.v[k] = a->v[i][k];
      s.omega[k] = a->omega ? a->omega[i][k] : 0.0;
    }
    for (int k = 0; k < 4; k++) s.quat[k] = a->quat ? a->quat[i][k] : 0.0;
    s.radius = a->radius ? a->radius[i] : 0.0;
    s.length = len ? len[i] : 0.0;
    s.rmass = a->rmass ? a->rmass[i] : 0.0;
    out[a->tag[i]] = s;
  }
  return out;
}

double max_state_difference(Lammps &a, Lammps &b, double omega_scale)
{
  const auto sa = snapshot(a), sb = snapshot(b);
  EXPECT_EQ(sa.size(), sb.size());
  double d = 0.0;
  for (const auto &[tag, s] : sa) {
    const auto &t = sb.at(tag);
    for (int k = 0; k < 3; k++) {
      d = std::fmax(d, std::fabs(s.x[k] - t.x[k]));
      d = std::fmax(d, std::fabs(s.v[k] - t.v[k]));
      d = std::fmax(d, std::fabs(s.omega[k] - t.omega[k]) / omega_scale);
    }
    for (int k = 0; k < 4; k++) d = std::fmax(d, std::fabs(s.quat[k] - t.quat[k]));
  }
  return d;
}

namespace {

class FixTestTorque : public Fix {
 public:
  FixTestTorque(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
  {
    if (narg == 7 && strcmp(arg[3], "const") == 0) {
      align = false;
      for (int k = 0; k < 3; k++) t[k] = utils::numeric(FLERR, arg[4 + k], false, lmp);
    } else if (narg == 5 && strcmp(arg[3], "align") == 0) {
      align = true;
      kappa = utils::numeric(FLERR, arg[4], false, lmp);
    } else
      error->all(FLERR, "Illegal fix test/torque command");
  }
  int setmask() override { return FixConst::POST_FORCE; }
  void setup(int vflag) override { post_force(vflag); }
  void post_force(int) override
  {
    for (int i = 0; i < atom->nlocal; i++) {
      if (!(atom->mask[i] & groupbit)) continue;
      double tq[3] = {t[0], t[1], t[2]};
      if (align) {
        double a[3];
        const double z[3] = {0.0, 0.0, 1.0};
        SpherocylKernel::quat_to_axis(atom->quat[i], a);
        SpherocylKernel::cross3(a, z, tq);
        for (int k = 0; k < 3; k++) tq[k] *= kappa;
      }
      for (int k = 0; k < 3; k++) atom->torque[i][k] += tq[k];
    }
  }

 private:
  bool align = false;
  double t[3] = {0.0, 0.0, 0.0}, kappa = 0.0;
};

Fix *create_test_torque(LAMMPS *lmp, int narg, char **arg)
{
  return new FixTestTorque(lmp, narg, arg);
}

}    // namespace

void register_test_torque(Lammps &l)
{
  (*l.lmp()->modify->fix_map)["test/torque"] = &create_test_torque;
}

std::string temp_path(const std::string &name)
{
  const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string prefix = info ? std::string(info->test_suite_name()) + "_" + info->name() + "_" : "";
  for (char &c : prefix)
    if (c == '/') c = '_';    // parameterised test names contain slashes
  return prefix + name;
}

void write_file(const std::string &path, const std::string &text)
{
  std::ofstream out(path);
  out << text;
}

}    // namespace SpherocylTest

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int rc = RUN_ALL_TESTS();
  MPI_Finalize();
  return rc;
}
