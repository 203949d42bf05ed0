/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders.
------------------------------------------------------------------------- */

#include "spherocyl_coeffs.h"

#include "error.h"
#include "lammps.h"
#include "utils.h"

#include <cctype>

using namespace LAMMPS_NS;

static const char *const KEYWORDS[5] = {"kn", "en", "kt", "gammat", "mu"};

bool SpherocylCoeffs::is_keyword(const std::string &word)
{
  for (const char *k : KEYWORDS)
    if (word == k) return true;
  return false;
}

SpherocylKernel::ContactCoeffs SpherocylCoeffs::parse(LAMMPS *lmp,
                                                      const std::vector<std::string> &words,
                                                      const std::string &command)
{
  enum { KN = 0, EN, KT, GAMMAT, MU };
  Error *error = lmp->error;
  // messages start with the command, capitalised: "Pair_coeff spherocyl/hooke kn = ..."
  std::string Cmd = command;
  if (!Cmd.empty()) Cmd[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(Cmd[0])));

  double c[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  bool seen[5] = {false, false, false, false, false};
  for (std::size_t iw = 0; iw < words.size(); iw += 2) {
    int which = -1;
    for (int k = 0; k < 5; k++)
      if (words[iw] == KEYWORDS[k]) which = k;
    if (which < 0)
      error->all(FLERR, "Unknown {} keyword {}: expected kn, en, kt, gammat or mu", command,
                 words[iw]);
    if (iw + 1 >= words.size())
      error->all(FLERR, "Missing value of {} keyword {}", command, words[iw]);
    c[which] = utils::numeric(FLERR, words[iw + 1], false, lmp);
    seen[which] = true;
  }
  if (!seen[KN] || !seen[EN]) error->all(FLERR, "{} needs both kn and en", Cmd);
  if (!(c[KN] > 0.0)) error->all(FLERR, "{} kn = {} must be > 0", Cmd, c[KN]);
  if (!(c[EN] > 0.0 && c[EN] <= 1.0))
    error->all(FLERR, "{} en = {} must be in (0, 1]", Cmd, c[EN]);
  if (!(c[KT] >= 0.0)) error->all(FLERR, "{} kt = {} must be >= 0", Cmd, c[KT]);
  if (!(c[GAMMAT] >= 0.0)) error->all(FLERR, "{} gammat = {} must be >= 0", Cmd, c[GAMMAT]);
  if (!(c[MU] >= 0.0)) error->all(FLERR, "{} mu = {} must be >= 0", Cmd, c[MU]);
  if (c[KT] == 0.0 && (c[GAMMAT] > 0.0 || c[MU] > 0.0))
    error->all(FLERR, "{} gammat and mu need a tangential spring kt > 0", Cmd);
  return SpherocylKernel::contact_coeffs(c[KN], c[EN], c[KT], c[GAMMAT], c[MU]);
}
