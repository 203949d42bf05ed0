/* ----------------------------------------------------------------------
   SPHEROCYL package for LAMMPS: soft spherocylinders, Kokkos variants.
------------------------------------------------------------------------- */

#include "atom_vec_spherocyl_kokkos.h"

#include "atom_kokkos.h"
#include "comm_kokkos.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "modify.h"

#include <type_traits>
#include <utility>

using namespace LAMMPS_NS;

namespace {

// which of our fields a buffer carries: forward comm the quaternion, borders also the length,
// exchange everything
enum Carry { COMM = 0, BORDER = 1, EXCHANGE = 2 };

// our fields in one memory space
template <class DeviceType> struct ExtraViews {
  spherocyl_view_t<DeviceType, tdual_spherocyl_4> quat, half;
  spherocyl_view_t<DeviceType, tdual_spherocyl_3> full;
  spherocyl_view_t<DeviceType, tdual_spherocyl_1d> length, density;

  explicit ExtraViews(AtomVecSpherocylKokkos *av) :
      quat(av->k_quat.template view<DeviceType>()),
      half(av->k_fincham_half.template view<DeviceType>()),
      full(av->k_fincham_full.template view<DeviceType>()),
      length(av->k_length.template view<DeviceType>()),
      density(av->k_density.template view<DeviceType>())
  {
  }

  // buffer row r from column m on <- atom j
  template <class Buf> KOKKOS_INLINE_FUNCTION void pack(const Buf &buf, int r, int m, int j,
                                                        int what) const
  {
    for (int k = 0; k < 4; k++) buf(r, m++) = quat(j, k);
    if (what == COMM) return;
    buf(r, m++) = length(j);
    if (what == BORDER) return;
    buf(r, m++) = density(j);
    for (int k = 0; k < 4; k++) buf(r, m++) = half(j, k);
    for (int k = 0; k < 3; k++) buf(r, m++) = full(j, k);
  }

  // atom i <- buffer row r from column m on
  template <class Buf> KOKKOS_INLINE_FUNCTION void unpack(const Buf &buf, int r, int m, int i,
                                                          int what) const
  {
    for (int k = 0; k < 4; k++) quat(i, k) = buf(r, m++);
    if (what == COMM) return;
    length(i) = buf(r, m++);
    if (what == BORDER) return;
    density(i) = buf(r, m++);
    for (int k = 0; k < 4; k++) half(i, k) = buf(r, m++);
    for (int k = 0; k < 3; k++) full(i, k) = buf(r, m++);
  }

  // atom i <- atom j (all fields: the exchange's hole filling)
  KOKKOS_INLINE_FUNCTION void copy(int i, int j) const
  {
    for (int k = 0; k < 4; k++) {
      quat(i, k) = quat(j, k);
      half(i, k) = half(j, k);
    }
    for (int k = 0; k < 3; k++) full(i, k) = full(j, k);
    length(i) = length(j);
    density(i) = density(j);
  }
};

template <class DeviceType> using Buf = typename SpherocylKK<DeviceType>::t_buf;

template <class DeviceType> Buf<DeviceType> rows_of(const tdual_comm_buf &buf, int ncol)
{
  const auto &b = buf.template view<DeviceType>();
  return Buf<DeviceType>(b.data(), (b.extent(0) * b.extent(1)) / ncol, ncol);
}

// entry ii of the fused self swaps (all swaps of one proc in one launch): which swap, and the
// ghost i + first(iswap) that copies atom j
template <class Scan, class List, class First, class G2L>
KOKKOS_INLINE_FUNCTION void fused_self_entry(int ii, const Scan &scan, const List &l,
                                             const First &first, const G2L &g, int &iswap,
                                             int &i, int &j)
{
  iswap = 0;
  while (ii >= scan(iswap)) iswap++;
  i = (iswap > 0) ? ii - scan(iswap - 1) : ii;
  const int nlocal = first(0);
  j = l(iswap, i);
  if (j >= nlocal) j = g(j - nlocal);
}

template <class DeviceType> constexpr ExecutionSpace space_of()
{
  return ExecutionSpaceFromDevice<DeviceType>::space;
}

// the device's or the host's copy of a (transform) DualView: sync, modify
template <class V> auto sync_hostkk(V &v, int) -> decltype(v.sync_hostkk(), void())
{
  v.sync_hostkk();
}
template <class V> void sync_hostkk(V &v, long)
{
  v.sync_host();
}
template <class V> auto modify_hostkk(V &v, int) -> decltype(v.modify_hostkk(), void())
{
  v.modify_hostkk();
}
template <class V> void modify_hostkk(V &v, long)
{
  v.modify_host();
}

bool is_hostkk(ExecutionSpace space)
{
#if SPHEROCYL_KOKKOS_API >= 2
  return space == HostKK;
#else
  (void) space;
  return false;
#endif
}

template <class V> void sync_field(V &v, ExecutionSpace space)
{
  if (space == Device) v.sync_device();
  else if (is_hostkk(space)) sync_hostkk(v, 0);
  else v.sync_host();
}

template <class V> void modify_field(V &v, ExecutionSpace space)
{
  if (space == Device) v.modify_device();
  else if (is_hostkk(space)) modify_hostkk(v, 0);
  else v.modify_host();
}

// every field of the style whose mask bit is set
template <class Fn>
void for_each_field(AtomKokkos *a, AtomVecSpherocylKokkos *av, spherocyl_mask_t mask, Fn fn)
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
  if (mask & SPHEROCYL_SHAPE_MASK) {
    fn(av->k_length);
    fn(av->k_density);
  }
  if (mask & SPHEROCYL_FINCHAM_MASK) {
    fn(av->k_fincham_half);
    fn(av->k_fincham_full);
  }
}

}    // namespace

/* ---------------------------------------------------------------------- */

AtomVecSpherocylKokkos::AtomVecSpherocylKokkos(LAMMPS *lmp) :
    AtomVec(lmp), AtomVecKokkos(lmp), AtomVecSpherocyl(lmp)
{
#if SPHEROCYL_KOKKOS_API >= 2
  // our fields go through the bonus hooks; only the exchange has a size of its own (the
  // forward and border sizes count them already, as registered fields)
  bonus_flag = 1;
  size_exchange_bonus = EXTRA_EXCHANGE;
  datamask_bonus = SPHEROCYL_ALL_MASK;
#else
  no_comm_vel_flag = 0;
  no_border_vel_flag = 0;
  unpack_exchange_indices_flag = 1;
  size_exchange = size_exchange_standard() + EXTRA_EXCHANGE;
#endif
}

AtomVecSpherocylKokkos::~AtomVecSpherocylKokkos()
{
  // AtomVecKokkos zeroes ngrow, so AtomVec frees none of the fields; ours are ours to free
  memoryKK->destroy_kokkos(k_quat, atom->quat);
  memoryKK->destroy_kokkos(k_length, length);
  memoryKK->destroy_kokkos(k_density, rho);
  memoryKK->destroy_kokkos(k_fincham_half, fincham_half);
  memoryKK->destroy_kokkos(k_fincham_full, fincham_full);
}

/* ---------------------------------------------------------------------- */

void AtomVecSpherocylKokkos::init()
{
  AtomVecSpherocyl::init();
#if SPHEROCYL_KOKKOS_API >= 2
  set_atom_masks();
  // the bonus hooks carry what the generic packing does not know; a LAMMPS that learned one of
  // these fields would pack it twice
  for (const char *f : {"quat", "length", "density", "fincham_half", "fincham_full"})
    if (field2mask(f) != EMPTY_MASK)
      error->all(FLERR, "Atom style spherocyl/kk: this LAMMPS's KOKKOS package packs the field "
                 "'{}' itself; this SPHEROCYL version does not support it", f);
#endif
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
  memoryKK->grow_kokkos(k_density, rho, nmax, "atom:density");
  memoryKK->grow_kokkos(k_fincham_half, fincham_half, nmax, "atom:fincham_half");
  memoryKK->grow_kokkos(k_fincham_full, fincham_full, nmax, "atom:fincham_full");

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
#if SPHEROCYL_KOKKOS_API >= 2
  // the generic packing of API 2 reads these
  d_tag = atomKK->k_tag.view_device();
  h_tag = atomKK->k_tag.view_host();
  d_type = atomKK->k_type.view_device();
  h_type = atomKK->k_type.view_host();
  d_mask = atomKK->k_mask.view_device();
  h_mask = atomKK->k_mask.view_host();
  d_image = atomKK->k_image.view_device();
  h_image = atomKK->k_image.view_host();
  d_x = atomKK->k_x.view_device();
  h_x = atomKK->k_x.view_hostkk();
  d_v = atomKK->k_v.view_device();
  h_v = atomKK->k_v.view_hostkk();
  d_f = atomKK->k_f.view_device();
  h_f = atomKK->k_f.view_hostkk();
  d_radius = atomKK->k_radius.view_device();
  h_radius = atomKK->k_radius.view_hostkk();
  d_rmass = atomKK->k_rmass.view_device();
  h_rmass = atomKK->k_rmass.view_hostkk();
  d_omega = atomKK->k_omega.view_device();
  h_omega = atomKK->k_omega.view_hostkk();
  d_torque = atomKK->k_torque.view_device();
  h_torque = atomKK->k_torque.view_hostkk();
#else
  h_x = atomKK->k_x.view_host();
  h_v = atomKK->k_v.view_host();
  h_f = atomKK->k_f.view_host();
#endif
  AtomVecSpherocyl::grow_pointers();
}

/* ----------------------------------------------------------------------
   sort atom arrays on the device (forces and torques are recomputed)
------------------------------------------------------------------------- */

void AtomVecSpherocylKokkos::sort_kokkos(Kokkos::BinSort<KeyViewType, BinOp> &Sorter)
{
  const spherocyl_mask_t sorted = X_MASK | V_MASK | TAG_MASK | TYPE_MASK | MASK_MASK |
      IMAGE_MASK | RADIUS_MASK | RMASS_MASK | OMEGA_MASK | SPHEROCYL_ALL_MASK;
  atomKK->sync(Device, sorted);
  const LMPDeviceType dev;
  Sorter.sort(dev, atomKK->k_tag.view<LMPDeviceType>());
  Sorter.sort(dev, atomKK->k_type.view<LMPDeviceType>());
  Sorter.sort(dev, atomKK->k_mask.view<LMPDeviceType>());
  Sorter.sort(dev, atomKK->k_image.view<LMPDeviceType>());
  Sorter.sort(dev, atomKK->k_x.view<LMPDeviceType>());
  Sorter.sort(dev, atomKK->k_v.view<LMPDeviceType>());
  Sorter.sort(dev, atomKK->k_omega.view<LMPDeviceType>());
  Sorter.sort(dev, atomKK->k_radius.view<LMPDeviceType>());
  Sorter.sort(dev, atomKK->k_rmass.view<LMPDeviceType>());
  Sorter.sort(dev, k_quat.view_device());
  Sorter.sort(dev, k_length.view_device());
  Sorter.sort(dev, k_density.view_device());
  Sorter.sort(dev, k_fincham_half.view_device());
  Sorter.sort(dev, k_fincham_full.view_device());
  atomKK->modified(Device, sorted);
}

/* ----------------------------------------------------------------------
   classic (host) forward comm: our fields go through the host copies
------------------------------------------------------------------------- */

static constexpr spherocyl_mask_t FORWARD_FIELDS = X_MASK | SPHEROCYL_QUAT_MASK;
static constexpr spherocyl_mask_t FORWARD_VEL_FIELDS = FORWARD_FIELDS | V_MASK | OMEGA_MASK;

int AtomVecSpherocylKokkos::pack_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  atomKK->sync(Host, FORWARD_FIELDS);
  return AtomVecSpherocyl::pack_comm(n, list, buf, pbc_flag, pbc);
}

int AtomVecSpherocylKokkos::pack_comm_vel(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  atomKK->sync(Host, FORWARD_VEL_FIELDS);
  return AtomVecSpherocyl::pack_comm_vel(n, list, buf, pbc_flag, pbc);
}

// the whole arrays are marked: the owned rows must be current on the host too
void AtomVecSpherocylKokkos::unpack_comm(int n, int first, double *buf)
{
  atomKK->sync(Host, FORWARD_FIELDS);
  AtomVecSpherocyl::unpack_comm(n, first, buf);
  atomKK->modified(Host, FORWARD_FIELDS);
}

void AtomVecSpherocylKokkos::unpack_comm_vel(int n, int first, double *buf)
{
  atomKK->sync(Host, FORWARD_VEL_FIELDS);
  AtomVecSpherocyl::unpack_comm_vel(n, first, buf);
  atomKK->modified(Host, FORWARD_VEL_FIELDS);
}

/* ----------------------------------------------------------------------
   host/device coherence of each field, by mask
------------------------------------------------------------------------- */

void AtomVecSpherocylKokkos::sync(ExecutionSpace space, spherocyl_mask_t mask)
{
  for_each_field(atomKK, this, mask, [space](auto &dv) { sync_field(dv, space); });
}

void AtomVecSpherocylKokkos::modified(ExecutionSpace space, spherocyl_mask_t mask)
{
  for_each_field(atomKK, this, mask, [space](auto &dv) { modify_field(dv, space); });
}

/* ----------------------------------------------------------------------
   our columns in the comm buffers: after the standard fields that the packing of the
   standard fields writes (x, v, and with API 2 the fields LAMMPS knows: radius, rmass, omega)
------------------------------------------------------------------------- */

#if SPHEROCYL_KOKKOS_API >= 2
namespace {
template <class F> int known_columns(const std::vector<std::string> &fields, F &&size_of)
{
  int n = 0;
  for (const auto &f : fields) n += size_of(f);
  return n;
}
}    // namespace

int AtomVecSpherocylKokkos::comm_offset(bool vel) const
{
  auto self = const_cast<AtomVecSpherocylKokkos *>(this);
  auto known = [self](const std::string &f) {
    return self->field2mask(f) != EMPTY_MASK ? self->field2size(f) : 0;
  };
  return vel ? 6 + known_columns(fields_comm_vel, known) : 3 + known_columns(fields_comm, known);
}

int AtomVecSpherocylKokkos::border_offset(bool vel) const
{
  auto self = const_cast<AtomVecSpherocylKokkos *>(this);
  auto known = [self](const std::string &f) {
    return self->field2mask(f) != EMPTY_MASK ? self->field2size(f) : 0;
  };
  return vel ? 9 + known_columns(fields_border_vel, known)
             : 6 + known_columns(fields_border, known);
}
#else
// our own layouts (the API 1 pack functions below): x [v omega] | quat;
// x tag type mask radius rmass [v omega] | quat length
int AtomVecSpherocylKokkos::comm_offset(bool vel) const
{
  return vel ? 9 : 3;
}

int AtomVecSpherocylKokkos::border_offset(bool vel) const
{
  return vel ? 14 : 8;
}
#endif

ExecutionSpace AtomVecSpherocylKokkos::comm_space() const
{
  return lmp->kokkos->forward_comm_on_host ? ExecutionSpaceFromDevice<LMPHostType>::space
                                           : Device;
}

/* ----------------------------------------------------------------------
   our fields in and out of buffers: one set of kernels for both APIs
------------------------------------------------------------------------- */

template <class DeviceType>
void AtomVecSpherocylKokkos::pack_extra(int n, const DAT::tdual_int_1d &list,
                                        const tdual_comm_buf &buf, int ncol, int offset, int what)
{
  const spherocyl_mask_t m =
      what == EXCHANGE ? SPHEROCYL_ALL_MASK : SPHEROCYL_QUAT_MASK | SPHEROCYL_SHAPE_MASK;
  atomKK->sync(space_of<DeviceType>(), m);
  const ExtraViews<DeviceType> a(this);
  const auto b = rows_of<DeviceType>(buf, ncol);
  const auto l = list.template view<DeviceType>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, n),
      KOKKOS_LAMBDA(const int &i) { a.pack(b, i, offset, l(i), what); });
}

template <class DeviceType>
void AtomVecSpherocylKokkos::unpack_extra(int n, int first, const tdual_comm_buf &buf, int ncol,
                                          int offset, int what)
{
  const spherocyl_mask_t m =
      what == COMM ? SPHEROCYL_QUAT_MASK : SPHEROCYL_QUAT_MASK | SPHEROCYL_SHAPE_MASK;
  atomKK->sync(space_of<DeviceType>(), m);
  const ExtraViews<DeviceType> a(this);
  const auto b = rows_of<DeviceType>(buf, ncol);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, n),
      KOKKOS_LAMBDA(const int &i) { a.unpack(b, i, offset, i + first, what); });
  atomKK->modified(space_of<DeviceType>(), m);
}

// one proc, one swap: ghost i + first is a copy of atom list(i)
template <class DeviceType>
void AtomVecSpherocylKokkos::copy_extra_self(int n, const DAT::tdual_int_1d &list, int first)
{
  atomKK->sync(space_of<DeviceType>(), SPHEROCYL_QUAT_MASK);
  const auto quat = k_quat.template view<DeviceType>();
  const auto l = list.template view<DeviceType>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, n), KOKKOS_LAMBDA(const int &i) {
        const int j = l(i);
        for (int k = 0; k < 4; k++) quat(i + first, k) = quat(j, k);
      });
  atomKK->modified(space_of<DeviceType>(), SPHEROCYL_QUAT_MASK);
}

// the atoms that leave go into the buffer; the last local atoms fill their holes
template <class DeviceType>
void AtomVecSpherocylKokkos::pack_exchange_extra(int nsend, const tdual_comm_buf &buf, int ncol,
                                                 int offset, const DAT::tdual_int_1d &sendlist,
                                                 const DAT::tdual_int_1d &copylist)
{
  atomKK->sync(space_of<DeviceType>(), SPHEROCYL_ALL_MASK);
  const ExtraViews<DeviceType> a(this);
  const auto b = rows_of<DeviceType>(buf, ncol);
  const auto send = sendlist.template view<DeviceType>();
  const auto copy = copylist.template view<DeviceType>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, nsend), KOKKOS_LAMBDA(const int &m) {
        const int i = send(m);
        a.pack(b, m, offset, i, EXCHANGE);
        const int j = copy(m);
        if (j > -1) a.copy(i, j);
      });
  atomKK->modified(space_of<DeviceType>(), SPHEROCYL_ALL_MASK);
}

template <class DeviceType>
void AtomVecSpherocylKokkos::unpack_exchange_extra(int nrecv, const tdual_comm_buf &buf,
                                                   int ncol, int offset,
                                                   const DAT::tdual_int_1d &indices)
{
  atomKK->sync(space_of<DeviceType>(), SPHEROCYL_ALL_MASK);
  const ExtraViews<DeviceType> a(this);
  const auto b = rows_of<DeviceType>(buf, ncol);
  const auto idx = indices.template view<DeviceType>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, nrecv), KOKKOS_LAMBDA(const int &m) {
        const int i = idx(m);
        if (i > -1) a.unpack(b, m, offset, i, EXCHANGE);
      });
  atomKK->modified(space_of<DeviceType>(), SPHEROCYL_ALL_MASK);
}

#if SPHEROCYL_KOKKOS_API >= 2

/* ----------------------------------------------------------------------
   API 2: AtomVecKokkos packs the standard fields, these hooks ours
------------------------------------------------------------------------- */

void AtomVecSpherocylKokkos::set_size_exchange()
{
  AtomVecKokkos::set_size_exchange();
  size_exchange += EXTRA_EXCHANGE;
}

void AtomVecSpherocylKokkos::sync_pinned(ExecutionSpace space, uint64_t mask, int async_flag)
{
  for_each_field(atomKK, this, mask, [&](auto &dv) {
    using V = std::decay_t<decltype(dv)>;
    const bool need = space == Device ? dv.need_sync_device() : dv.need_sync_host();
    if (!need) return;
    if constexpr (std::is_same_v<V, tdual_spherocyl_1d> || std::is_same_v<V, tdual_spherocyl_3> ||
                  std::is_same_v<V, tdual_spherocyl_4> || std::is_same_v<V, DAT::tdual_int_1d> ||
                  std::is_same_v<V, DAT::tdual_tagint_1d> ||
                  std::is_same_v<V, DAT::tdual_imageint_1d>)
      perform_pinned_copy(dv, space, async_flag);
    else
      perform_pinned_copy_transform(dv, space, async_flag);
  });
}

void AtomVecSpherocylKokkos::pack_comm_bonus_kokkos(const int &n, const DAT::tdual_int_1d &list,
                                                    const DAT::tdual_double_2d_lr &buf,
                                                    int vel_flag)
{
  const int ncol = vel_flag ? size_forward + size_velocity : size_forward;
  if (comm_space() == Device)
    pack_extra<LMPDeviceType>(n, list, buf, ncol, comm_offset(vel_flag), COMM);
  else
    pack_extra<LMPHostType>(n, list, buf, ncol, comm_offset(vel_flag), COMM);
}

void AtomVecSpherocylKokkos::unpack_comm_bonus_kokkos(const int &n, const int &nfirst,
                                                      const DAT::tdual_double_2d_lr &buf,
                                                      int vel_flag)
{
  const int ncol = vel_flag ? size_forward + size_velocity : size_forward;
  if (comm_space() == Device)
    unpack_extra<LMPDeviceType>(n, nfirst, buf, ncol, comm_offset(vel_flag), COMM);
  else
    unpack_extra<LMPHostType>(n, nfirst, buf, ncol, comm_offset(vel_flag), COMM);
}

void AtomVecSpherocylKokkos::pack_comm_self_bonus_kokkos(const int &n,
                                                         const DAT::tdual_int_1d &list,
                                                         const int nfirst)
{
  if (comm_space() == Device) copy_extra_self<LMPDeviceType>(n, list, nfirst);
  else copy_extra_self<LMPHostType>(n, list, nfirst);
}

template <class D>
void AtomVecSpherocylKokkos::copy_extra_self_fused(int n, const DAT::tdual_int_2d_lr &list, const DAT::tdual_int_1d &sendnum_scan, const DAT::tdual_int_1d &firstrecv, const DAT::tdual_int_1d &g2l)
{
  atomKK->sync(space_of<D>(), SPHEROCYL_QUAT_MASK);
  const auto quat = k_quat.template view<D>();
  const auto l = list.template view<D>();
  const auto scan = sendnum_scan.template view<D>();
  const auto first = firstrecv.template view<D>();
  const auto g = g2l.template view<D>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<D>(0, n), KOKKOS_LAMBDA(const int &ii) {
        int iswap, i, j;
        fused_self_entry(ii, scan, l, first, g, iswap, i, j);
        for (int k = 0; k < 4; k++) quat(i + first(iswap), k) = quat(j, k);
      });
  atomKK->modified(space_of<D>(), SPHEROCYL_QUAT_MASK);
}

// one proc, all swaps in one launch (CommKokkos::forward_comm_device)
void AtomVecSpherocylKokkos::pack_comm_self_fused_bonus_kokkos(
    const int &n, const DAT::tdual_int_2d_lr &list, const DAT::tdual_int_1d &sendnum_scan,
    const DAT::tdual_int_1d &firstrecv, const DAT::tdual_int_1d &g2l)
{
  if (comm_space() == Device) copy_extra_self_fused<LMPDeviceType>(n, list, sendnum_scan, firstrecv, g2l);
  else copy_extra_self_fused<LMPHostType>(n, list, sendnum_scan, firstrecv, g2l);
}

void AtomVecSpherocylKokkos::pack_border_bonus_kokkos(int n, DAT::tdual_int_1d k_sendlist,
                                                      DAT::tdual_double_2d_lr &buf,
                                                      ExecutionSpace space, int vel_flag)
{
  const int ncol = vel_flag ? size_border + size_velocity : size_border;
  if (space == Device)
    pack_extra<LMPDeviceType>(n, k_sendlist, buf, ncol, border_offset(vel_flag), BORDER);
  else
    pack_extra<LMPHostType>(n, k_sendlist, buf, ncol, border_offset(vel_flag), BORDER);
}

void AtomVecSpherocylKokkos::unpack_border_bonus_kokkos(const int &n, const int &nfirst,
                                                        const DAT::tdual_double_2d_lr &buf,
                                                        ExecutionSpace space, int vel_flag)
{
  const int ncol = vel_flag ? size_border + size_velocity : size_border;
  if (space == Device)
    unpack_extra<LMPDeviceType>(n, nfirst, buf, ncol, border_offset(vel_flag), BORDER);
  else
    unpack_extra<LMPHostType>(n, nfirst, buf, ncol, border_offset(vel_flag), BORDER);
}

void AtomVecSpherocylKokkos::pack_exchange_bonus_kokkos(const int &nsend,
                                                        DAT::tdual_double_2d_lr &buf,
                                                        DAT::tdual_int_1d k_sendlist,
                                                        DAT::tdual_int_1d k_copylist,
                                                        DAT::tdual_int_1d /*k_copylist_bonus*/,
                                                        ExecutionSpace space)
{
  const int offset = size_exchange - EXTRA_EXCHANGE;
  if (space == Device)
    pack_exchange_extra<LMPDeviceType>(nsend, buf, size_exchange, offset, k_sendlist, k_copylist);
  else
    pack_exchange_extra<LMPHostType>(nsend, buf, size_exchange, offset, k_sendlist, k_copylist);
}

void AtomVecSpherocylKokkos::unpack_exchange_bonus_kokkos(DAT::tdual_double_2d_lr &k_buf,
                                                          int nrecv, ExecutionSpace space,
                                                          DAT::tdual_int_1d &k_indices)
{
  const int offset = size_exchange - EXTRA_EXCHANGE, nrows = nrecv / size_exchange;
  if (space == Device)
    unpack_exchange_extra<LMPDeviceType>(nrows, k_buf, size_exchange, offset, k_indices);
  else
    unpack_exchange_extra<LMPHostType>(nrows, k_buf, size_exchange, offset, k_indices);
}

#else

/* ----------------------------------------------------------------------
   API 1: our own pack methods for the standard fields, then our fields
------------------------------------------------------------------------- */

namespace {

// the standard fields of the style in one memory space
template <class DeviceType> struct StandardViews {
  using KK = SpherocylKK<DeviceType>;
  using AT = ArrayTypes<DeviceType>;
  typename KK::t_x x;
  typename KK::t_v v, omega;
  typename AT::t_tagint_1d tag;
  typename AT::t_int_1d type, mask;
  typename AT::t_imageint_1d image;
  typename KK::t_float_1d radius, rmass;

  explicit StandardViews(AtomKokkos *a) :
      x(a->k_x.template view<DeviceType>()), v(a->k_v.template view<DeviceType>()),
      omega(a->k_omega.template view<DeviceType>()), tag(a->k_tag.template view<DeviceType>()),
      type(a->k_type.template view<DeviceType>()), mask(a->k_mask.template view<DeviceType>()),
      image(a->k_image.template view<DeviceType>()),
      radius(a->k_radius.template view<DeviceType>()),
      rmass(a->k_rmass.template view<DeviceType>())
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

}    // namespace

// standard columns of the exchange buffer: size x v tag type mask image radius rmass omega
int AtomVecSpherocylKokkos::size_exchange_standard() const
{
  return 16;
}

template <class DeviceType>
int AtomVecSpherocylKokkos::pack_comm_impl(int n, const DAT::tdual_int_1d &list,
                                           const DAT::tdual_xfloat_2d &buf, int pbc_flag,
                                           const int *pbc, bool vel)
{
  const ExecutionSpace space = space_of<DeviceType>();
  atomKK->sync(space,
               (vel ? X_MASK | V_MASK | OMEGA_MASK | MASK_MASK : X_MASK) | SPHEROCYL_QUAT_MASK);
  const SwapShift s =
      comm_shift(domain, pbc_flag, pbc, vel ? deform_vremap : 0, deform_groupbit, h_rate);
  const int offset = comm_offset(vel), ncol = offset + EXTRA_COMM;
  const StandardViews<DeviceType> a(atomKK);
  const ExtraViews<DeviceType> e(this);
  const auto b = rows_of<DeviceType>(buf, ncol);
  const auto l = list.template view<DeviceType>();
  // one kernel for the standard fields and ours: it runs every step, per swap
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, n), KOKKOS_LAMBDA(const int &i) {
        const int j = l(i);
        for (int k = 0; k < 3; k++) b(i, k) = a.x(j, k) + s.dx[k];
        if (vel) {
          const bool remap = s.vremap_groupbit && (a.mask(j) & s.vremap_groupbit);
          for (int k = 0; k < 3; k++) b(i, 3 + k) = a.v(j, k) + (remap ? s.dv[k] : 0.0);
          for (int k = 0; k < 3; k++) b(i, 6 + k) = a.omega(j, k);
        }
        e.pack(b, i, offset, j, COMM);
      });
  return n * ncol;
}

template <class DeviceType>
void AtomVecSpherocylKokkos::unpack_comm_impl(int n, int nfirst, const DAT::tdual_xfloat_2d &buf,
                                              bool vel)
{
  const ExecutionSpace space = space_of<DeviceType>();
  const spherocyl_mask_t m = (vel ? X_MASK | V_MASK | OMEGA_MASK : X_MASK) | SPHEROCYL_QUAT_MASK;
  atomKK->sync(space, m);
  const int offset = comm_offset(vel), ncol = offset + EXTRA_COMM;
  const StandardViews<DeviceType> a(atomKK);
  const ExtraViews<DeviceType> e(this);
  const auto b = rows_of<DeviceType>(buf, ncol);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, n), KOKKOS_LAMBDA(const int &i) {
        const int j = i + nfirst;
        for (int k = 0; k < 3; k++) a.x(j, k) = b(i, k);
        if (vel) {
          for (int k = 0; k < 3; k++) a.v(j, k) = b(i, 3 + k);
          for (int k = 0; k < 3; k++) a.omega(j, k) = b(i, 6 + k);
        }
        e.unpack(b, i, offset, j, COMM);
      });
  atomKK->modified(space, m);
}

int AtomVecSpherocylKokkos::pack_comm_kokkos(const int &n, const DAT::tdual_int_1d &list,
                                             const DAT::tdual_xfloat_2d &buf,
                                             const int &pbc_flag, const int pbc[])
{
  if (comm_space() != Device) return pack_comm_impl<LMPHostType>(n, list, buf, pbc_flag, pbc, false);
  return pack_comm_impl<LMPDeviceType>(n, list, buf, pbc_flag, pbc, false);
}

void AtomVecSpherocylKokkos::unpack_comm_kokkos(const int &n, const int &nfirst,
                                                const DAT::tdual_xfloat_2d &buf)
{
  if (comm_space() != Device) unpack_comm_impl<LMPHostType>(n, nfirst, buf, false);
  else unpack_comm_impl<LMPDeviceType>(n, nfirst, buf, false);
}

int AtomVecSpherocylKokkos::pack_comm_vel_kokkos(const int &n, const DAT::tdual_int_1d &list,
                                                 const DAT::tdual_xfloat_2d &buf,
                                                 const int &pbc_flag, const int pbc[])
{
  if (comm_space() != Device) return pack_comm_impl<LMPHostType>(n, list, buf, pbc_flag, pbc, true);
  return pack_comm_impl<LMPDeviceType>(n, list, buf, pbc_flag, pbc, true);
}

void AtomVecSpherocylKokkos::unpack_comm_vel_kokkos(const int &n, const int &nfirst,
                                                    const DAT::tdual_xfloat_2d &buf)
{
  if (comm_space() != Device) unpack_comm_impl<LMPHostType>(n, nfirst, buf, true);
  else unpack_comm_impl<LMPDeviceType>(n, nfirst, buf, true);
}

template <class D>
void AtomVecSpherocylKokkos::comm_self_on(int n, const DAT::tdual_int_1d &list, int nfirst, int pbc_flag, const int *pbc)
{
  const SwapShift s = comm_shift(domain, pbc_flag, pbc, 0, 0, h_rate);
  atomKK->sync(space_of<D>(), X_MASK);
  const StandardViews<D> a(atomKK);
  const auto l = list.template view<D>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<D>(0, n), KOKKOS_LAMBDA(const int &i) {
        const int j = l(i);
        for (int k = 0; k < 3; k++) a.x(i + nfirst, k) = a.x(j, k) + s.dx[k];
      });
  atomKK->modified(space_of<D>(), X_MASK);
  copy_extra_self<D>(n, list, nfirst);
}

int AtomVecSpherocylKokkos::pack_comm_self(const int &n, const DAT::tdual_int_1d &list,
                                           const int nfirst, const int &pbc_flag,
                                           const int pbc[])
{
  if (comm_space() != Device) comm_self_on<LMPHostType>(n, list, nfirst, pbc_flag, pbc);
  else comm_self_on<LMPDeviceType>(n, list, nfirst, pbc_flag, pbc);
  return n * (comm_offset(false) + EXTRA_COMM);
}

template <class D>
void AtomVecSpherocylKokkos::comm_self_fused_on(int n, const DAT::tdual_int_2d &list, const DAT::tdual_int_1d &sendnum_scan, const DAT::tdual_int_1d &firstrecv, const DAT::tdual_int_1d &pbc_flag, const DAT::tdual_int_2d &pbc, const DAT::tdual_int_1d &g2l)
{
  const X_FLOAT xprd = domain->xprd, yprd = domain->yprd, zprd = domain->zprd;
  const X_FLOAT xy = domain->xy, xz = domain->xz, yz = domain->yz;
  atomKK->sync(space_of<D>(), X_MASK | SPHEROCYL_QUAT_MASK);
  const StandardViews<D> a(atomKK);
  const auto quat = k_quat.template view<D>();
  const auto l = list.template view<D>();
  const auto pb = pbc.template view<D>();
  const auto pf = pbc_flag.template view<D>();
  const auto first = firstrecv.template view<D>();
  const auto scan = sendnum_scan.template view<D>();
  const auto g = g2l.template view<D>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<D>(0, n), KOKKOS_LAMBDA(const int &ii) {
        int iswap, i, j;
        fused_self_entry(ii, scan, l, first, g, iswap, i, j);
        const int nf = first(iswap);
        X_FLOAT dx = 0.0, dy = 0.0, dz = 0.0;
        if (pf(ii)) {
          dx = pb(ii, 0) * xprd + pb(ii, 5) * xy + pb(ii, 4) * xz;
          dy = pb(ii, 1) * yprd + pb(ii, 3) * yz;
          dz = pb(ii, 2) * zprd;
        }
        a.x(i + nf, 0) = a.x(j, 0) + dx;
        a.x(i + nf, 1) = a.x(j, 1) + dy;
        a.x(i + nf, 2) = a.x(j, 2) + dz;
        for (int k = 0; k < 4; k++) quat(i + nf, k) = quat(j, k);
      });
  atomKK->modified(space_of<D>(), X_MASK | SPHEROCYL_QUAT_MASK);
}

// one proc, all swaps in one launch (CommKokkos::forward_comm_device, no ghost velocities)
int AtomVecSpherocylKokkos::pack_comm_self_fused(const int &n, const DAT::tdual_int_2d &list,
                                                 const DAT::tdual_int_1d &sendnum_scan,
                                                 const DAT::tdual_int_1d &firstrecv,
                                                 const DAT::tdual_int_1d &pbc_flag,
                                                 const DAT::tdual_int_2d &pbc,
                                                 const DAT::tdual_int_1d &g2l)
{
  if (comm_space() != Device) comm_self_fused_on<LMPHostType>(n, list, sendnum_scan, firstrecv, pbc_flag, pbc, g2l);
  else comm_self_fused_on<LMPDeviceType>(n, list, sendnum_scan, firstrecv, pbc_flag, pbc, g2l);
  return n * (comm_offset(false) + EXTRA_COMM);
}

template <class DeviceType>
int AtomVecSpherocylKokkos::pack_border_impl(int n, DAT::tdual_int_1d &list,
                                             DAT::tdual_xfloat_2d &buf, int pbc_flag,
                                             const int *pbc, bool vel)
{
  const ExecutionSpace space = space_of<DeviceType>();
  atomKK->sync(space, X_MASK | TAG_MASK | TYPE_MASK | MASK_MASK | RADIUS_MASK | RMASS_MASK |
                   (vel ? V_MASK | OMEGA_MASK : 0));
  const SwapShift s =
      border_shift(domain, pbc_flag, pbc, vel ? deform_vremap : 0, deform_groupbit, h_rate);
  const int ncol = border_offset(vel) + EXTRA_BORDER;
  const StandardViews<DeviceType> a(atomKK);
  const auto b = rows_of<DeviceType>(buf, ncol);
  const auto l = list.template view<DeviceType>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, n), KOKKOS_LAMBDA(const int &i) {
        const int j = l(i);
        for (int k = 0; k < 3; k++) b(i, k) = a.x(j, k) + s.dx[k];
        b(i, 3) = d_ubuf(a.tag(j)).d;
        b(i, 4) = d_ubuf(a.type(j)).d;
        b(i, 5) = d_ubuf(a.mask(j)).d;
        b(i, 6) = a.radius(j);
        b(i, 7) = a.rmass(j);
        if (vel) {
          const bool remap = s.vremap_groupbit && (a.mask(j) & s.vremap_groupbit);
          for (int k = 0; k < 3; k++) b(i, 8 + k) = a.v(j, k) + (remap ? s.dv[k] : 0.0);
          for (int k = 0; k < 3; k++) b(i, 11 + k) = a.omega(j, k);
        }
      });
  pack_extra<DeviceType>(n, list, buf, ncol, border_offset(vel), BORDER);
  return n * ncol;
}

template <class DeviceType>
void AtomVecSpherocylKokkos::unpack_border_impl(int n, int nfirst,
                                                const DAT::tdual_xfloat_2d &buf, bool vel)
{
  const ExecutionSpace space = space_of<DeviceType>();
  const spherocyl_mask_t m = X_MASK | TAG_MASK | TYPE_MASK | MASK_MASK | RADIUS_MASK |
      RMASS_MASK | (vel ? V_MASK | OMEGA_MASK : 0);
  while (nfirst + n >= nmax) grow(0);
  atomKK->sync(space, m);
  const int ncol = border_offset(vel) + EXTRA_BORDER;
  const StandardViews<DeviceType> a(atomKK);
  const auto b = rows_of<DeviceType>(buf, ncol);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<DeviceType>(0, n), KOKKOS_LAMBDA(const int &i) {
        const int j = i + nfirst;
        for (int k = 0; k < 3; k++) a.x(j, k) = b(i, k);
        a.tag(j) = (tagint) d_ubuf(b(i, 3)).i;
        a.type(j) = (int) d_ubuf(b(i, 4)).i;
        a.mask(j) = (int) d_ubuf(b(i, 5)).i;
        a.radius(j) = b(i, 6);
        a.rmass(j) = b(i, 7);
        if (vel) {
          for (int k = 0; k < 3; k++) a.v(j, k) = b(i, 8 + k);
          for (int k = 0; k < 3; k++) a.omega(j, k) = b(i, 11 + k);
        }
      });
  atomKK->modified(space, m);
  unpack_extra<DeviceType>(n, nfirst, buf, ncol, border_offset(vel), BORDER);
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

template <class D>
void AtomVecSpherocylKokkos::exchange_pack_on(int nsend, DAT::tdual_xfloat_2d &k_buf,
                                              const DAT::tdual_int_1d &k_sendlist,
                                              const DAT::tdual_int_1d &k_copylist)
{
  const int ncol = size_exchange, std_cols = size_exchange_standard();
  const spherocyl_mask_t m = X_MASK | V_MASK | TAG_MASK | TYPE_MASK | MASK_MASK | IMAGE_MASK |
      RADIUS_MASK | RMASS_MASK | OMEGA_MASK;
  atomKK->sync(space_of<D>(), m);
  const StandardViews<D> a(atomKK);
  const auto b = rows_of<D>(k_buf, ncol);
  const auto send = k_sendlist.template view<D>();
  const auto copy = k_copylist.template view<D>();
  // our fields first: the standard kernel moves atom j into the hole i
  pack_exchange_extra<D>(nsend, k_buf, ncol, std_cols, k_sendlist, k_copylist);
  Kokkos::parallel_for(
      Kokkos::RangePolicy<D>(0, nsend), KOKKOS_LAMBDA(const int &s) {
        const int i = send(s);
        b(s, 0) = ncol;
        for (int k = 0; k < 3; k++) b(s, 1 + k) = a.x(i, k);
        for (int k = 0; k < 3; k++) b(s, 4 + k) = a.v(i, k);
        b(s, 7) = d_ubuf(a.tag(i)).d;
        b(s, 8) = d_ubuf(a.type(i)).d;
        b(s, 9) = d_ubuf(a.mask(i)).d;
        b(s, 10) = d_ubuf(a.image(i)).d;
        b(s, 11) = a.radius(i);
        b(s, 12) = a.rmass(i);
        for (int k = 0; k < 3; k++) b(s, 13 + k) = a.omega(i, k);
        const int j = copy(s);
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
        }
      });
  atomKK->modified(space_of<D>(), m);
}

int AtomVecSpherocylKokkos::pack_exchange_kokkos(const int &nsend, DAT::tdual_xfloat_2d &k_buf,
                                                 DAT::tdual_int_1d k_sendlist,
                                                 DAT::tdual_int_1d k_copylist,
                                                 ExecutionSpace space)
{
  const int ncol = size_exchange;
  const int bcol = k_buf.view<LMPHostType>().extent(1);
  if (nsend > (int) (k_buf.view<LMPHostType>().extent(0) * bcol) / ncol)
    k_buf.resize(nsend * ncol / bcol + 1, bcol);
  if (space == Host) exchange_pack_on<LMPHostType>(nsend, k_buf, k_sendlist, k_copylist);
  else exchange_pack_on<LMPDeviceType>(nsend, k_buf, k_sendlist, k_copylist);
  return nsend * ncol;
}

template <class D>
void AtomVecSpherocylKokkos::exchange_unpack_on(int nrows, DAT::tdual_xfloat_2d &k_buf, int dim,
                                                double lo, double hi,
                                                DAT::tdual_int_1d &k_indices)
{
  const int ncol = size_exchange;
  const spherocyl_mask_t m = X_MASK | V_MASK | TAG_MASK | TYPE_MASK | MASK_MASK | IMAGE_MASK |
      RADIUS_MASK | RMASS_MASK | OMEGA_MASK;
  atomKK->sync(space_of<D>(), m);
  k_count.template modify<LMPHostType>();
  k_count.template sync<D>();
  const StandardViews<D> a(atomKK);
  const auto b = rows_of<D>(k_buf, ncol);
  const auto count = k_count.template view<D>();
  const auto idx = k_indices.template view<D>();
  Kokkos::parallel_for(
      Kokkos::RangePolicy<D>(0, nrows), KOKKOS_LAMBDA(const int &r) {
        const X_FLOAT xd = b(r, dim + 1);
        int i = -1;
        if (xd >= lo && xd < hi) {
          i = Kokkos::atomic_fetch_add(&count(0), 1);
          for (int k = 0; k < 3; k++) a.x(i, k) = b(r, 1 + k);
          for (int k = 0; k < 3; k++) a.v(i, k) = b(r, 4 + k);
          a.tag(i) = (tagint) d_ubuf(b(r, 7)).i;
          a.type(i) = (int) d_ubuf(b(r, 8)).i;
          a.mask(i) = (int) d_ubuf(b(r, 9)).i;
          a.image(i) = (imageint) d_ubuf(b(r, 10)).i;
          a.radius(i) = b(r, 11);
          a.rmass(i) = b(r, 12);
          for (int k = 0; k < 3; k++) a.omega(i, k) = b(r, 13 + k);
        }
        idx(r) = i;
      });
  k_count.template modify<D>();
  k_count.template sync<LMPHostType>();
  k_indices.template modify<D>();
  atomKK->modified(space_of<D>(), m);
  unpack_exchange_extra<D>(nrows, k_buf, ncol, size_exchange_standard(), k_indices);
}

int AtomVecSpherocylKokkos::unpack_exchange_kokkos(DAT::tdual_xfloat_2d &k_buf, int nrecv,
                                                   int nlocal, int dim, X_FLOAT lo, X_FLOAT hi,
                                                   ExecutionSpace space,
                                                   DAT::tdual_int_1d &k_indices)
{
  const int nrows = nrecv / size_exchange;
  while (nlocal + nrows >= nmax) grow(0);
  // our fields need the destination of each received atom: make the indices if the caller
  // did not ask for them
  if (k_indices.view_host().data() == nullptr || (int) k_indices.extent(0) < nrows)
    k_indices = DAT::tdual_int_1d("atom:exchange_indices", nrows);
  k_count.view_host()(0) = nlocal;
  if (space == Host) exchange_unpack_on<LMPHostType>(nrows, k_buf, dim, lo, hi, k_indices);
  else exchange_unpack_on<LMPDeviceType>(nrows, k_buf, dim, lo, hi, k_indices);
  return k_count.view_host()(0);
}

void AtomVecSpherocylKokkos::sync_overlapping_device(ExecutionSpace space, unsigned int mask)
{
  for_each_field(atomKK, this, mask, [this, space](auto &dv) {
    if (space == Device ? dv.need_sync_device() : dv.need_sync_host())
      perform_async_copy(dv, space);
  });
}

#endif
