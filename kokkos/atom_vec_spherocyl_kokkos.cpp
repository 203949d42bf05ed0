/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#include "atom_vec_spherocyl_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "comm_kokkos.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "modify.h"

using namespace LAMMPS_NS;

// fields that forward comm moves every step (ghost velocities add V_MASK | OMEGA_MASK)
static constexpr unsigned int COMM_MASK = X_MASK | SPHEROCYL_QUAT_MASK;
static constexpr unsigned int COMM_VEL_MASK = COMM_MASK | V_MASK | OMEGA_MASK;
static constexpr unsigned int BORDER_MASK =
    X_MASK | TAG_MASK | TYPE_MASK | MASK_MASK | SPHEROCYL_QUAT_MASK | SPHEROCYL_SHAPE_MASK;
static constexpr unsigned int BORDER_VEL_MASK = BORDER_MASK | V_MASK | OMEGA_MASK;
static constexpr unsigned int EXCHANGE_MASK = X_MASK | V_MASK | TAG_MASK | TYPE_MASK |
    MASK_MASK | IMAGE_MASK | OMEGA_MASK | SPHEROCYL_QUAT_MASK | SPHEROCYL_SHAPE_MASK;
static constexpr unsigned int SORT_MASK = EXCHANGE_MASK;

// buffer columns: forward comm x(3) quat(4) [v(3) omega(3)];
// borders x(3) tag type mask radius rmass quat(4) length [v(3) omega(3)]
static constexpr int COMM_SIZE = 7, COMM_VEL_SIZE = 13;
static constexpr int BORDER_SIZE = 13, BORDER_VEL_SIZE = 19;

namespace {

// all per-atom views of the style in one memory space
template <class DeviceType> struct SpherocylViews {
  using AT = ArrayTypes<DeviceType>;
  typename AT::t_x_array x;
  typename AT::t_v_array v, omega;
  typename AT::t_tagint_1d tag;
  typename AT::t_int_1d type, mask;
  typename AT::t_imageint_1d image;
  typename AT::t_float_1d radius, rmass, length;
  typename AT::t_mu_array quat;

  SpherocylViews(AtomKokkos *a, AtomVecSpherocylKokkos *av) :
      x(a->k_x.template view<DeviceType>()), v(a->k_v.template view<DeviceType>()),
      omega(a->k_omega.template view<DeviceType>()), tag(a->k_tag.template view<DeviceType>()),
      type(a->k_type.template view<DeviceType>()), mask(a->k_mask.template view<DeviceType>()),
      image(a->k_image.template view<DeviceType>()),
      radius(a->k_radius.template view<DeviceType>()),
      rmass(a->k_rmass.template view<DeviceType>()),
      length(av->k_length.template view<DeviceType>()),
      quat(av->k_quat.template view<DeviceType>())
  {
  }
};

// periodic image shift of positions (and, with deform remap, velocities) for one swap
struct SwapShift {
  X_FLOAT dx[3] = {0.0, 0.0, 0.0};
  V_FLOAT dv[3] = {0.0, 0.0, 0.0};
  int vremap_groupbit = 0;    // 0: no velocity remap
};

SwapShift comm_shift(Domain *domain, int pbc_flag, const int *pbc, int deform_vremap,
                     int deform_groupbit, const double *h_rate)
{
  SwapShift s;
  if (!pbc_flag) return s;
  // xy, xz, yz are 0 for orthogonal boxes
  s.dx[0] = pbc[0] * domain->xprd + pbc[5] * domain->xy + pbc[4] * domain->xz;
  s.dx[1] = pbc[1] * domain->yprd + pbc[3] * domain->yz;
  s.dx[2] = pbc[2] * domain->zprd;
  if (deform_vremap) {
    s.dv[0] = pbc[0] * h_rate[0] + pbc[5] * h_rate[5] + pbc[4] * h_rate[4];
    s.dv[1] = pbc[1] * h_rate[1] + pbc[3] * h_rate[3];
    s.dv[2] = pbc[2] * h_rate[2];
    s.vremap_groupbit = deform_groupbit;
  }
  return s;
}

// borders: triclinic boxes are in lamda coords there, so the shift is the image count itself
SwapShift border_shift(Domain *domain, int pbc_flag, const int *pbc, int deform_vremap,
                       int deform_groupbit, const double *h_rate)
{
  SwapShift s = comm_shift(domain, pbc_flag, pbc, deform_vremap, deform_groupbit, h_rate);
  if (pbc_flag && domain->triclinic)
    for (int k = 0; k < 3; k++) s.dx[k] = pbc[k];
  return s;
}

/* ---------------------------------------------------------------------- */

template <class DeviceType> struct PackCommFunctor {
  typedef DeviceType device_type;
  SpherocylViews<DeviceType> a;
  typename ArrayTypes<DeviceType>::t_xfloat_2d_um buf;
  typename ArrayTypes<DeviceType>::t_int_1d_const list;
  SwapShift s;
  int vel;

  PackCommFunctor(const SpherocylViews<DeviceType> &a_, const DAT::tdual_xfloat_2d &buf_,
                  const DAT::tdual_int_1d &list_, const SwapShift &s_, int vel_) :
      a(a_), list(list_.template view<DeviceType>()), s(s_), vel(vel_)
  {
    const int ncol = vel ? COMM_VEL_SIZE : COMM_SIZE;
    const auto &b = buf_.template view<DeviceType>();
    buffer_view<DeviceType>(buf, buf_, (b.extent(0) * b.extent(1)) / ncol, ncol);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &i) const
  {
    const int j = list(i);
    for (int k = 0; k < 3; k++) buf(i, k) = a.x(j, k) + s.dx[k];
    for (int k = 0; k < 4; k++) buf(i, 3 + k) = a.quat(j, k);
    if (vel) {
      const bool remap = s.vremap_groupbit && (a.mask(j) & s.vremap_groupbit);
      for (int k = 0; k < 3; k++) buf(i, 7 + k) = a.v(j, k) + (remap ? s.dv[k] : 0.0);
      for (int k = 0; k < 3; k++) buf(i, 10 + k) = a.omega(j, k);
    }
  }
};

template <class DeviceType> struct UnpackCommFunctor {
  typedef DeviceType device_type;
  SpherocylViews<DeviceType> a;
  typename ArrayTypes<DeviceType>::t_xfloat_2d_const_um buf;
  int first, vel;

  UnpackCommFunctor(const SpherocylViews<DeviceType> &a_, const DAT::tdual_xfloat_2d &buf_,
                    int first_, int vel_) :
      a(a_), first(first_), vel(vel_)
  {
    const int ncol = vel ? COMM_VEL_SIZE : COMM_SIZE;
    const auto &b = buf_.template view<DeviceType>();
    buf = typename ArrayTypes<DeviceType>::t_xfloat_2d_const_um(
        b.data(), (b.extent(0) * b.extent(1)) / ncol, ncol);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &i) const
  {
    const int j = i + first;
    for (int k = 0; k < 3; k++) a.x(j, k) = buf(i, k);
    for (int k = 0; k < 4; k++) a.quat(j, k) = buf(i, 3 + k);
    if (vel) {
      for (int k = 0; k < 3; k++) a.v(j, k) = buf(i, 7 + k);
      for (int k = 0; k < 3; k++) a.omega(j, k) = buf(i, 10 + k);
    }
  }
};

// one proc, one swap: copy straight into the ghost slots
template <class DeviceType> struct CommSelfFunctor {
  typedef DeviceType device_type;
  SpherocylViews<DeviceType> a;
  typename ArrayTypes<DeviceType>::t_int_1d_const list;
  SwapShift s;
  int first;

  CommSelfFunctor(const SpherocylViews<DeviceType> &a_, const DAT::tdual_int_1d &list_,
                  const SwapShift &s_, int first_) :
      a(a_), list(list_.template view<DeviceType>()), s(s_), first(first_)
  {
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &i) const
  {
    const int j = list(i);
    for (int k = 0; k < 3; k++) a.x(i + first, k) = a.x(j, k) + s.dx[k];
    for (int k = 0; k < 4; k++) a.quat(i + first, k) = a.quat(j, k);
  }
};

// one proc, all swaps in one launch (CommKokkos::forward_comm_device, no ghost velocities)
template <class DeviceType> struct CommSelfFusedFunctor {
  typedef DeviceType device_type;
  using AT = ArrayTypes<DeviceType>;
  SpherocylViews<DeviceType> a;
  typename AT::t_int_2d_const list, pbc;
  typename AT::t_int_1d_const pbc_flag, firstrecv, sendnum_scan, g2l;
  X_FLOAT xprd, yprd, zprd, xy, xz, yz;

  CommSelfFusedFunctor(const SpherocylViews<DeviceType> &a_, const DAT::tdual_int_2d &list_,
                       const DAT::tdual_int_2d &pbc_, const DAT::tdual_int_1d &pbc_flag_,
                       const DAT::tdual_int_1d &firstrecv_,
                       const DAT::tdual_int_1d &sendnum_scan_, const DAT::tdual_int_1d &g2l_,
                       Domain *domain) :
      a(a_), list(list_.template view<DeviceType>()), pbc(pbc_.template view<DeviceType>()),
      pbc_flag(pbc_flag_.template view<DeviceType>()),
      firstrecv(firstrecv_.template view<DeviceType>()),
      sendnum_scan(sendnum_scan_.template view<DeviceType>()),
      g2l(g2l_.template view<DeviceType>()), xprd(domain->xprd), yprd(domain->yprd),
      zprd(domain->zprd), xy(domain->xy), xz(domain->xz), yz(domain->yz)
  {
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &ii) const
  {
    int iswap = 0;
    while (ii >= sendnum_scan[iswap]) iswap++;
    const int i = (iswap > 0) ? ii - sendnum_scan[iswap - 1] : ii;
    const int nfirst = firstrecv[iswap];
    const int nlocal = firstrecv[0];
    int j = list(iswap, i);
    if (j >= nlocal) j = g2l(j - nlocal);

    X_FLOAT dx = 0.0, dy = 0.0, dz = 0.0;
    if (pbc_flag(ii)) {
      dx = pbc(ii, 0) * xprd + pbc(ii, 5) * xy + pbc(ii, 4) * xz;
      dy = pbc(ii, 1) * yprd + pbc(ii, 3) * yz;
      dz = pbc(ii, 2) * zprd;
    }
    a.x(i + nfirst, 0) = a.x(j, 0) + dx;
    a.x(i + nfirst, 1) = a.x(j, 1) + dy;
    a.x(i + nfirst, 2) = a.x(j, 2) + dz;
    for (int k = 0; k < 4; k++) a.quat(i + nfirst, k) = a.quat(j, k);
  }
};

/* ---------------------------------------------------------------------- */

template <class DeviceType> struct PackBorderFunctor {
  typedef DeviceType device_type;
  SpherocylViews<DeviceType> a;
  typename ArrayTypes<DeviceType>::t_xfloat_2d_um buf;
  typename ArrayTypes<DeviceType>::t_int_1d_const list;
  SwapShift s;
  int vel;

  PackBorderFunctor(const SpherocylViews<DeviceType> &a_, const DAT::tdual_xfloat_2d &buf_,
                    const DAT::tdual_int_1d &list_, const SwapShift &s_, int vel_) :
      a(a_), list(list_.template view<DeviceType>()), s(s_), vel(vel_)
  {
    const int ncol = vel ? BORDER_VEL_SIZE : BORDER_SIZE;
    const auto &b = buf_.template view<DeviceType>();
    buffer_view<DeviceType>(buf, buf_, (b.extent(0) * b.extent(1)) / ncol, ncol);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &i) const
  {
    const int j = list(i);
    for (int k = 0; k < 3; k++) buf(i, k) = a.x(j, k) + s.dx[k];
    buf(i, 3) = d_ubuf(a.tag(j)).d;
    buf(i, 4) = d_ubuf(a.type(j)).d;
    buf(i, 5) = d_ubuf(a.mask(j)).d;
    buf(i, 6) = a.radius(j);
    buf(i, 7) = a.rmass(j);
    for (int k = 0; k < 4; k++) buf(i, 8 + k) = a.quat(j, k);
    buf(i, 12) = a.length(j);
    if (vel) {
      const bool remap = s.vremap_groupbit && (a.mask(j) & s.vremap_groupbit);
      for (int k = 0; k < 3; k++) buf(i, 13 + k) = a.v(j, k) + (remap ? s.dv[k] : 0.0);
      for (int k = 0; k < 3; k++) buf(i, 16 + k) = a.omega(j, k);
    }
  }
};

template <class DeviceType> struct UnpackBorderFunctor {
  typedef DeviceType device_type;
  SpherocylViews<DeviceType> a;
  typename ArrayTypes<DeviceType>::t_xfloat_2d_const_um buf;
  int first, vel;

  UnpackBorderFunctor(const SpherocylViews<DeviceType> &a_, const DAT::tdual_xfloat_2d &buf_,
                      int first_, int vel_) :
      a(a_), first(first_), vel(vel_)
  {
    const int ncol = vel ? BORDER_VEL_SIZE : BORDER_SIZE;
    const auto &b = buf_.template view<DeviceType>();
    buf = typename ArrayTypes<DeviceType>::t_xfloat_2d_const_um(
        b.data(), (b.extent(0) * b.extent(1)) / ncol, ncol);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &i) const
  {
    const int j = i + first;
    for (int k = 0; k < 3; k++) a.x(j, k) = buf(i, k);
    a.tag(j) = (tagint) d_ubuf(buf(i, 3)).i;
    a.type(j) = (int) d_ubuf(buf(i, 4)).i;
    a.mask(j) = (int) d_ubuf(buf(i, 5)).i;
    a.radius(j) = buf(i, 6);
    a.rmass(j) = buf(i, 7);
    for (int k = 0; k < 4; k++) a.quat(j, k) = buf(i, 8 + k);
    a.length(j) = buf(i, 12);
    if (vel) {
      for (int k = 0; k < 3; k++) a.v(j, k) = buf(i, 13 + k);
      for (int k = 0; k < 3; k++) a.omega(j, k) = buf(i, 16 + k);
    }
  }
};

/* ---------------------------------------------------------------------- */

template <class DeviceType> struct PackExchangeFunctor {
  typedef DeviceType device_type;
  SpherocylViews<DeviceType> a;
  typename ArrayTypes<DeviceType>::t_xfloat_2d_um buf;
  typename ArrayTypes<DeviceType>::t_int_1d_const sendlist, copylist;

  PackExchangeFunctor(const SpherocylViews<DeviceType> &a_, const DAT::tdual_xfloat_2d &buf_,
                      const DAT::tdual_int_1d &sendlist_, const DAT::tdual_int_1d &copylist_) :
      a(a_), sendlist(sendlist_.template view<DeviceType>()),
      copylist(copylist_.template view<DeviceType>())
  {
    constexpr int ncol = AtomVecSpherocylKokkos::SIZE_EXCHANGE;
    const auto &b = buf_.template view<DeviceType>();
    buffer_view<DeviceType>(buf, buf_, (b.extent(0) * b.extent(1)) / ncol, ncol);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &mysend) const
  {
    const int i = sendlist(mysend);
    buf(mysend, 0) = AtomVecSpherocylKokkos::SIZE_EXCHANGE;
    for (int k = 0; k < 3; k++) buf(mysend, 1 + k) = a.x(i, k);
    for (int k = 0; k < 3; k++) buf(mysend, 4 + k) = a.v(i, k);
    buf(mysend, 7) = d_ubuf(a.tag(i)).d;
    buf(mysend, 8) = d_ubuf(a.type(i)).d;
    buf(mysend, 9) = d_ubuf(a.mask(i)).d;
    buf(mysend, 10) = d_ubuf(a.image(i)).d;
    buf(mysend, 11) = a.radius(i);
    buf(mysend, 12) = a.rmass(i);
    for (int k = 0; k < 3; k++) buf(mysend, 13 + k) = a.omega(i, k);
    for (int k = 0; k < 4; k++) buf(mysend, 16 + k) = a.quat(i, k);
    buf(mysend, 20) = a.length(i);

    // the last local atoms fill the holes left by the sent ones
    const int j = copylist(mysend);
    if (j > -1) {
      for (int k = 0; k < 3; k++) {
        a.x(i, k) = a.x(j, k);
        a.v(i, k) = a.v(j, k);
        a.omega(i, k) = a.omega(j, k);
      }
      a.tag(i) = a.tag(j);
      a.type(i) = a.type(j);
      a.mask(i) = a.mask(j);
      a.image(i) = a.image(j);
      a.radius(i) = a.radius(j);
      a.rmass(i) = a.rmass(j);
      for (int k = 0; k < 4; k++) a.quat(i, k) = a.quat(j, k);
      a.length(i) = a.length(j);
    }
  }
};

template <class DeviceType, int OUTPUT_INDICES> struct UnpackExchangeFunctor {
  typedef DeviceType device_type;
  SpherocylViews<DeviceType> a;
  typename ArrayTypes<DeviceType>::t_xfloat_2d_um buf;
  typename ArrayTypes<DeviceType>::t_int_1d nlocal, indices;
  int dim;
  X_FLOAT lo, hi;

  UnpackExchangeFunctor(const SpherocylViews<DeviceType> &a_, const DAT::tdual_xfloat_2d &buf_,
                        DAT::tdual_int_1d &nlocal_, DAT::tdual_int_1d &indices_, int dim_,
                        X_FLOAT lo_, X_FLOAT hi_) :
      a(a_), nlocal(nlocal_.template view<DeviceType>()),
      indices(indices_.template view<DeviceType>()), dim(dim_), lo(lo_), hi(hi_)
  {
    constexpr int ncol = AtomVecSpherocylKokkos::SIZE_EXCHANGE;
    const auto &b = buf_.template view<DeviceType>();
    buffer_view<DeviceType>(buf, buf_, (b.extent(0) * b.extent(1)) / ncol, ncol);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int &myrecv) const
  {
    const X_FLOAT xd = buf(myrecv, dim + 1);
    int i = -1;
    if (xd >= lo && xd < hi) {
      i = Kokkos::atomic_fetch_add(&nlocal(0), 1);
      for (int k = 0; k < 3; k++) a.x(i, k) = buf(myrecv, 1 + k);
      for (int k = 0; k < 3; k++) a.v(i, k) = buf(myrecv, 4 + k);
      a.tag(i) = (tagint) d_ubuf(buf(myrecv, 7)).i;
      a.type(i) = (int) d_ubuf(buf(myrecv, 8)).i;
      a.mask(i) = (int) d_ubuf(buf(myrecv, 9)).i;
      a.image(i) = (imageint) d_ubuf(buf(myrecv, 10)).i;
      a.radius(i) = buf(myrecv, 11);
      a.rmass(i) = buf(myrecv, 12);
      for (int k = 0; k < 3; k++) a.omega(i, k) = buf(myrecv, 13 + k);
      for (int k = 0; k < 4; k++) a.quat(i, k) = buf(myrecv, 16 + k);
      a.length(i) = buf(myrecv, 20);
    }
    if (OUTPUT_INDICES) indices(myrecv) = i;
  }
};

}    // namespace

/* ---------------------------------------------------------------------- */

AtomVecSpherocylKokkos::AtomVecSpherocylKokkos(LAMMPS *lmp) :
    AtomVec(lmp), AtomVecKokkos(lmp), AtomVecSpherocyl(lmp)
{
  no_comm_vel_flag = 0;
  no_border_vel_flag = 0;
  unpack_exchange_indices_flag = 1;
  size_exchange = SIZE_EXCHANGE;
}

AtomVecSpherocylKokkos::~AtomVecSpherocylKokkos()
{
  // AtomVecKokkos zeroes ngrow, so AtomVec frees none of the fields; ours are ours to free
  memoryKK->destroy_kokkos(k_quat, atom->quat);
  memoryKK->destroy_kokkos(k_length, length);
}

/* ----------------------------------------------------------------------
   grow atom arrays: n = 0 grows by a chunk, n > 0 allocates to size n
------------------------------------------------------------------------- */

void AtomVecSpherocylKokkos::grow(int n)
{
  auto DELTA = LMP_KOKKOS_AV_DELTA;
  int step = MAX(DELTA, nmax * 0.01);
  if (n == 0) nmax += step;
  else nmax = n;
  atomKK->nmax = nmax;
  if (nmax < 0 || nmax > MAXSMALLINT) error->one(FLERR, "Per-processor system is too big");

  atomKK->sync(Device, ALL_MASK);
  atomKK->modified(Device, ALL_MASK);

  memoryKK->grow_kokkos(atomKK->k_tag, atomKK->tag, nmax, "atom:tag");
  memoryKK->grow_kokkos(atomKK->k_type, atomKK->type, nmax, "atom:type");
  memoryKK->grow_kokkos(atomKK->k_mask, atomKK->mask, nmax, "atom:mask");
  memoryKK->grow_kokkos(atomKK->k_image, atomKK->image, nmax, "atom:image");
  memoryKK->grow_kokkos(atomKK->k_x, atomKK->x, nmax, "atom:x");
  memoryKK->grow_kokkos(atomKK->k_v, atomKK->v, nmax, "atom:v");
  memoryKK->grow_kokkos(atomKK->k_f, atomKK->f, nmax, "atom:f");
  memoryKK->grow_kokkos(atomKK->k_radius, atomKK->radius, nmax, "atom:radius");
  memoryKK->grow_kokkos(atomKK->k_rmass, atomKK->rmass, nmax, "atom:rmass");
  memoryKK->grow_kokkos(atomKK->k_omega, atomKK->omega, nmax, "atom:omega");
  memoryKK->grow_kokkos(atomKK->k_torque, atomKK->torque, nmax, "atom:torque");
  memoryKK->grow_kokkos(k_quat, atomKK->quat, nmax, "atom:quat");
  memoryKK->grow_kokkos(k_length, length, nmax, "atom:length");

  grow_pointers();
  atomKK->sync(Host, ALL_MASK);

  if (atom->nextra_grow)
    for (int iextra = 0; iextra < atom->nextra_grow; iextra++)
      modify->fix[atom->extra_grow[iextra]]->grow_arrays(nmax);
}

/* ---------------------------------------------------------------------- */

void AtomVecSpherocylKokkos::grow_pointers()
{
  tag = atomKK->tag;
  type = atomKK->type;
  mask = atomKK->mask;
  image = atomKK->image;
  x = atomKK->x;
  v = atomKK->v;
  f = atomKK->f;
  h_x = atomKK->k_x.h_view;
  h_v = atomKK->k_v.h_view;
  h_f = atomKK->k_f.h_view;
  AtomVecSpherocyl::grow_pointers();
}

/* ----------------------------------------------------------------------
   sort atom arrays on device
------------------------------------------------------------------------- */

void AtomVecSpherocylKokkos::sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &Sorter)
{
  atomKK->sync(Device, SORT_MASK);
  SpherocylViews<LMPDeviceType> a(atomKK, this);
  Sorter.sort(LMPDeviceType(), a.tag);
  Sorter.sort(LMPDeviceType(), a.type);
  Sorter.sort(LMPDeviceType(), a.mask);
  Sorter.sort(LMPDeviceType(), a.image);
  Sorter.sort(LMPDeviceType(), a.x);
  Sorter.sort(LMPDeviceType(), a.v);
  Sorter.sort(LMPDeviceType(), a.omega);
  Sorter.sort(LMPDeviceType(), a.radius);
  Sorter.sort(LMPDeviceType(), a.rmass);
  Sorter.sort(LMPDeviceType(), a.length);
  Sorter.sort(LMPDeviceType(), a.quat);
  atomKK->modified(Device, SORT_MASK);
}

/* ----------------------------------------------------------------------
   forward communication
------------------------------------------------------------------------- */

template <class DeviceType>
int AtomVecSpherocylKokkos::pack_comm_impl(int n, const DAT::tdual_int_1d &list,
                                           const DAT::tdual_xfloat_2d &buf, int pbc_flag,
                                           const int *pbc, bool vel)
{
  const ExecutionSpace space = ExecutionSpaceFromDevice<DeviceType>::space;
  atomKK->sync(space, vel ? COMM_VEL_MASK : COMM_MASK);
  const SwapShift s =
      comm_shift(domain, pbc_flag, pbc, vel ? deform_vremap : 0, deform_groupbit, h_rate);
  PackCommFunctor<DeviceType> f(SpherocylViews<DeviceType>(atomKK, this), buf, list, s, vel);
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, n), f);
  return n * (vel ? COMM_VEL_SIZE : COMM_SIZE);
}

template <class DeviceType>
void AtomVecSpherocylKokkos::unpack_comm_impl(int n, int nfirst, const DAT::tdual_xfloat_2d &buf,
                                              bool vel)
{
  const ExecutionSpace space = ExecutionSpaceFromDevice<DeviceType>::space;
  const unsigned int m = vel ? COMM_VEL_MASK : COMM_MASK;
  atomKK->sync(space, m);
  UnpackCommFunctor<DeviceType> f(SpherocylViews<DeviceType>(atomKK, this), buf, nfirst, vel);
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, n), f);
  atomKK->modified(space, m);
}

int AtomVecSpherocylKokkos::pack_comm_kokkos(const int &n, const DAT::tdual_int_1d &list,
                                             const DAT::tdual_xfloat_2d &buf,
                                             const int &pbc_flag, const int pbc[])
{
  if (lmp->kokkos->forward_comm_on_host)
    return pack_comm_impl<LMPHostType>(n, list, buf, pbc_flag, pbc, false);
  return pack_comm_impl<LMPDeviceType>(n, list, buf, pbc_flag, pbc, false);
}

void AtomVecSpherocylKokkos::unpack_comm_kokkos(const int &n, const int &nfirst,
                                                const DAT::tdual_xfloat_2d &buf)
{
  if (lmp->kokkos->forward_comm_on_host) unpack_comm_impl<LMPHostType>(n, nfirst, buf, false);
  else unpack_comm_impl<LMPDeviceType>(n, nfirst, buf, false);
}

int AtomVecSpherocylKokkos::pack_comm_vel_kokkos(const int &n, const DAT::tdual_int_1d &list,
                                                 const DAT::tdual_xfloat_2d &buf,
                                                 const int &pbc_flag, const int pbc[])
{
  if (lmp->kokkos->forward_comm_on_host)
    return pack_comm_impl<LMPHostType>(n, list, buf, pbc_flag, pbc, true);
  return pack_comm_impl<LMPDeviceType>(n, list, buf, pbc_flag, pbc, true);
}

void AtomVecSpherocylKokkos::unpack_comm_vel_kokkos(const int &n, const int &nfirst,
                                                    const DAT::tdual_xfloat_2d &buf)
{
  if (lmp->kokkos->forward_comm_on_host) unpack_comm_impl<LMPHostType>(n, nfirst, buf, true);
  else unpack_comm_impl<LMPDeviceType>(n, nfirst, buf, true);
}

int AtomVecSpherocylKokkos::pack_comm_self(const int &n, const DAT::tdual_int_1d &list,
                                           const int nfirst, const int &pbc_flag,
                                           const int pbc[])
{
  const SwapShift s = comm_shift(domain, pbc_flag, pbc, 0, 0, h_rate);
  if (lmp->kokkos->forward_comm_on_host) {
    atomKK->sync(Host, COMM_MASK);
    CommSelfFunctor<LMPHostType> f(SpherocylViews<LMPHostType>(atomKK, this), list, s, nfirst);
    Kokkos::parallel_for(Kokkos::RangePolicy<LMPHostType>(0, n), f);
    atomKK->modified(Host, COMM_MASK);
  } else {
    atomKK->sync(Device, COMM_MASK);
    CommSelfFunctor<LMPDeviceType> f(SpherocylViews<LMPDeviceType>(atomKK, this), list, s,
                                     nfirst);
    Kokkos::parallel_for(Kokkos::RangePolicy<LMPDeviceType>(0, n), f);
    atomKK->modified(Device, COMM_MASK);
  }
  return n * COMM_SIZE;
}

int AtomVecSpherocylKokkos::pack_comm_self_fused(const int &n, const DAT::tdual_int_2d &list,
                                                 const DAT::tdual_int_1d &sendnum_scan,
                                                 const DAT::tdual_int_1d &firstrecv,
                                                 const DAT::tdual_int_1d &pbc_flag,
                                                 const DAT::tdual_int_2d &pbc,
                                                 const DAT::tdual_int_1d &g2l)
{
  if (lmp->kokkos->forward_comm_on_host) {
    atomKK->sync(Host, COMM_MASK);
    CommSelfFusedFunctor<LMPHostType> f(SpherocylViews<LMPHostType>(atomKK, this), list, pbc,
                                        pbc_flag, firstrecv, sendnum_scan, g2l, domain);
    Kokkos::parallel_for(Kokkos::RangePolicy<LMPHostType>(0, n), f);
    atomKK->modified(Host, COMM_MASK);
  } else {
    atomKK->sync(Device, COMM_MASK);
    CommSelfFusedFunctor<LMPDeviceType> f(SpherocylViews<LMPDeviceType>(atomKK, this), list,
                                          pbc, pbc_flag, firstrecv, sendnum_scan, g2l, domain);
    Kokkos::parallel_for(Kokkos::RangePolicy<LMPDeviceType>(0, n), f);
    atomKK->modified(Device, COMM_MASK);
  }
  return n * COMM_SIZE;
}

/* ----------------------------------------------------------------------
   borders: ghosts get shape, orientation (and velocities)
------------------------------------------------------------------------- */

template <class DeviceType>
int AtomVecSpherocylKokkos::pack_border_impl(int n, DAT::tdual_int_1d &list,
                                             DAT::tdual_xfloat_2d &buf, int pbc_flag,
                                             const int *pbc, bool vel)
{
  const ExecutionSpace space = ExecutionSpaceFromDevice<DeviceType>::space;
  atomKK->sync(space, vel ? BORDER_VEL_MASK : BORDER_MASK);
  const SwapShift s =
      border_shift(domain, pbc_flag, pbc, vel ? deform_vremap : 0, deform_groupbit, h_rate);
  PackBorderFunctor<DeviceType> f(SpherocylViews<DeviceType>(atomKK, this), buf, list, s, vel);
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, n), f);
  return n * (vel ? BORDER_VEL_SIZE : BORDER_SIZE);
}

template <class DeviceType>
void AtomVecSpherocylKokkos::unpack_border_impl(int n, int nfirst,
                                                const DAT::tdual_xfloat_2d &buf, bool vel)
{
  const ExecutionSpace space = ExecutionSpaceFromDevice<DeviceType>::space;
  const unsigned int m = vel ? BORDER_VEL_MASK : BORDER_MASK;
  while (nfirst + n >= nmax) grow(0);
  atomKK->sync(space, m);
  UnpackBorderFunctor<DeviceType> f(SpherocylViews<DeviceType>(atomKK, this), buf, nfirst, vel);
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, n), f);
  atomKK->modified(space, m);
}

int AtomVecSpherocylKokkos::pack_border_kokkos(int n, DAT::tdual_int_1d k_sendlist,
                                               DAT::tdual_xfloat_2d buf, int pbc_flag,
                                               int *pbc, ExecutionSpace space)
{
  if (space == Host) return pack_border_impl<LMPHostType>(n, k_sendlist, buf, pbc_flag, pbc, false);
  return pack_border_impl<LMPDeviceType>(n, k_sendlist, buf, pbc_flag, pbc, false);
}

void AtomVecSpherocylKokkos::unpack_border_kokkos(const int &n, const int &nfirst,
                                                  const DAT::tdual_xfloat_2d &buf,
                                                  ExecutionSpace space)
{
  if (space == Host) unpack_border_impl<LMPHostType>(n, nfirst, buf, false);
  else unpack_border_impl<LMPDeviceType>(n, nfirst, buf, false);
}

int AtomVecSpherocylKokkos::pack_border_vel_kokkos(int n, DAT::tdual_int_1d k_sendlist,
                                                   DAT::tdual_xfloat_2d buf, int pbc_flag,
                                                   int *pbc, ExecutionSpace space)
{
  if (space == Host) return pack_border_impl<LMPHostType>(n, k_sendlist, buf, pbc_flag, pbc, true);
  return pack_border_impl<LMPDeviceType>(n, k_sendlist, buf, pbc_flag, pbc, true);
}

void AtomVecSpherocylKokkos::unpack_border_vel_kokkos(const int &n, const int &nfirst,
                                                      const DAT::tdual_xfloat_2d &buf,
                                                      ExecutionSpace space)
{
  if (space == Host) unpack_border_impl<LMPHostType>(n, nfirst, buf, true);
  else unpack_border_impl<LMPDeviceType>(n, nfirst, buf, true);
}

/* ----------------------------------------------------------------------
   exchange: atoms that leave, and the ones that arrive
------------------------------------------------------------------------- */

int AtomVecSpherocylKokkos::pack_exchange_kokkos(const int &nsend, DAT::tdual_xfloat_2d &k_buf,
                                                 DAT::tdual_int_1d k_sendlist,
                                                 DAT::tdual_int_1d k_copylist,
                                                 ExecutionSpace space)
{
  size_exchange = SIZE_EXCHANGE;
  const int ncol = k_buf.view<LMPHostType>().extent(1);
  if (nsend > (int) (k_buf.view<LMPHostType>().extent(0) * ncol) / size_exchange)
    k_buf.resize(nsend * size_exchange / ncol + 1, ncol);

  atomKK->sync(space, EXCHANGE_MASK);
  if (space == Host) {
    PackExchangeFunctor<LMPHostType> f(SpherocylViews<LMPHostType>(atomKK, this), k_buf,
                                       k_sendlist, k_copylist);
    Kokkos::parallel_for(Kokkos::RangePolicy<LMPHostType>(0, nsend), f);
  } else {
    PackExchangeFunctor<LMPDeviceType> f(SpherocylViews<LMPDeviceType>(atomKK, this), k_buf,
                                         k_sendlist, k_copylist);
    Kokkos::parallel_for(Kokkos::RangePolicy<LMPDeviceType>(0, nsend), f);
  }
  atomKK->modified(space, EXCHANGE_MASK);
  return nsend * size_exchange;
}

int AtomVecSpherocylKokkos::unpack_exchange_kokkos(DAT::tdual_xfloat_2d &k_buf, int nrecv,
                                                   int nlocal, int dim, X_FLOAT lo, X_FLOAT hi,
                                                   ExecutionSpace space,
                                                   DAT::tdual_int_1d &k_indices)
{
  const int nrecv_atoms = nrecv / size_exchange;
  while (nlocal + nrecv_atoms >= nmax) grow(0);
  atomKK->sync(space, EXCHANGE_MASK);

  k_count.h_view(0) = nlocal;
  const bool indices = k_indices.h_view.data() != nullptr;
  if (space == Host) {
    SpherocylViews<LMPHostType> a(atomKK, this);
    auto policy = Kokkos::RangePolicy<LMPHostType>(0, nrecv_atoms);
    if (indices)
      Kokkos::parallel_for(policy, UnpackExchangeFunctor<LMPHostType, 1>(a, k_buf, k_count,
                                                                         k_indices, dim, lo, hi));
    else
      Kokkos::parallel_for(policy, UnpackExchangeFunctor<LMPHostType, 0>(a, k_buf, k_count,
                                                                         k_indices, dim, lo, hi));
  } else {
    k_count.modify<LMPHostType>();
    k_count.sync<LMPDeviceType>();
    SpherocylViews<LMPDeviceType> a(atomKK, this);
    auto policy = Kokkos::RangePolicy<LMPDeviceType>(0, nrecv_atoms);
    if (indices)
      Kokkos::parallel_for(policy, UnpackExchangeFunctor<LMPDeviceType, 1>(
                                       a, k_buf, k_count, k_indices, dim, lo, hi));
    else
      Kokkos::parallel_for(policy, UnpackExchangeFunctor<LMPDeviceType, 0>(
                                       a, k_buf, k_count, k_indices, dim, lo, hi));
    k_count.modify<LMPDeviceType>();
    k_count.sync<LMPHostType>();
  }
  atomKK->modified(space, EXCHANGE_MASK);
  return k_count.h_view(0);
}

/* ----------------------------------------------------------------------
   host/device coherence of each field, by mask
------------------------------------------------------------------------- */

namespace {
template <class Fn> void for_each_field(AtomKokkos *a, AtomVecSpherocylKokkos *av,
                                        unsigned int mask, Fn fn)
{
  if (mask & X_MASK) fn(a->k_x);
  if (mask & V_MASK) fn(a->k_v);
  if (mask & F_MASK) fn(a->k_f);
  if (mask & TAG_MASK) fn(a->k_tag);
  if (mask & TYPE_MASK) fn(a->k_type);
  if (mask & MASK_MASK) fn(a->k_mask);
  if (mask & IMAGE_MASK) fn(a->k_image);
  if (mask & RADIUS_MASK) fn(a->k_radius);
  if (mask & RMASS_MASK) fn(a->k_rmass);
  if (mask & OMEGA_MASK) fn(a->k_omega);
  if (mask & TORQUE_MASK) fn(a->k_torque);
  if (mask & SPHEROCYL_QUAT_MASK) fn(av->k_quat);
  if (mask & SPHEROCYL_LENGTH_MASK) fn(av->k_length);
}
}    // namespace

void AtomVecSpherocylKokkos::sync(ExecutionSpace space, unsigned int mask)
{
  if (space == Device)
    for_each_field(atomKK, this, mask, [](auto &dv) { dv.template sync<LMPDeviceType>(); });
  else
    for_each_field(atomKK, this, mask, [](auto &dv) { dv.template sync<LMPHostType>(); });
}

void AtomVecSpherocylKokkos::modified(ExecutionSpace space, unsigned int mask)
{
  if (space == Device)
    for_each_field(atomKK, this, mask, [](auto &dv) { dv.template modify<LMPDeviceType>(); });
  else
    for_each_field(atomKK, this, mask, [](auto &dv) { dv.template modify<LMPHostType>(); });
}

void AtomVecSpherocylKokkos::sync_overlapping_device(ExecutionSpace space, unsigned int mask)
{
  if (space == Device)
    for_each_field(atomKK, this, mask, [this, space](auto &dv) {
      if (dv.template need_sync<LMPDeviceType>()) perform_async_copy(dv, space);
    });
  else
    for_each_field(atomKK, this, mask, [this, space](auto &dv) {
      if (dv.template need_sync<LMPHostType>()) perform_async_copy(dv, space);
    });
}
