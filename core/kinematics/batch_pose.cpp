#include "core/kinematics/batch_pose.h"

#include <algorithm>
#include <cstring>

#include "core/kinematics/fast_sincos.h"

namespace glance {

namespace {

constexpr int L = BatchPoser::kLanes;

// out = a * b for lane matrices a and a constant matrix b (column-major, b[col][row]).
// `a` and `out` are different matrices: __restrict lets every lane loop be one vector op.
template <class Mat>
inline void mul_const(const Mat& __restrict a, const glm::dmat3& b, Mat& __restrict out) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const double b0 = b[c][0], b1 = b[c][1], b2 = b[c][2];
      for (int l = 0; l < L; ++l)
        out.m[c * 3 + r][l] =
            a.m[0 * 3 + r][l] * b0 + a.m[1 * 3 + r][l] * b1 + a.m[2 * 3 + r][l] * b2;
    }
}

// x = x * R_axis for per-lane sines and cosines.
template <class Mat>
inline void right_rotate(Mat& __restrict x, int axis, const double* __restrict s,
                         const double* __restrict c) {
  const int a = axis == 0 ? 1 : axis == 1 ? 2 : 0;
  const int b = axis == 0 ? 2 : axis == 1 ? 0 : 1;
  for (int r = 0; r < 3; ++r)
    for (int l = 0; l < L; ++l) {
      const double xa = x.m[a * 3 + r][l], xb = x.m[b * 3 + r][l];
      x.m[a * 3 + r][l] = c[l] * xa + s[l] * xb;
      x.m[b * 3 + r][l] = c[l] * xb - s[l] * xa;
    }
}

// dst = src, in vector moves: a struct copy of this size becomes `rep movsq`, which costs
// several times as much here.
template <class Mat>
inline void copy_lanes(const Mat& __restrict src, Mat& __restrict dst) {
  for (int e = 0; e < 9; ++e)
    for (int l = 0; l < L; ++l) dst.m[e][l] = src.m[e][l];
}

// A bone's axis frame and rotation on every lane: W = W_parent * (C_parent^-1 * C) (the root:
// its axis C), then its rotation dofs, the last first; R = W * C^-1 (a child without rotation
// dofs: its parent's). `parent`, `parent_rotation`: the parent's lanes (null for the root);
// `row(channel)`: the channel's row in sine/cosine.
template <class Mat, class Row>
inline void frame_and_rotation_lanes(const Skeleton& sk, int b, const Mat* parent,
                                     const Mat* parent_rotation, const double* sine,
                                     const double* cosine, Row row, Mat& w, Mat& rot) {
  const BoneChannels& ch = sk.channels(b);
  if (!parent) {
    const glm::dmat3& c = sk.axis(b);
    for (int e = 0; e < 9; ++e)
      for (int l = 0; l < L; ++l) w.m[e][l] = c[e / 3][e % 3];
  } else if (!sk.parent_to_axis_is_identity(b)) {
    mul_const(*parent, sk.parent_to_axis(b), w);
  } else {
    copy_lanes(*parent, w);
  }
  for (int r = ch.rot_count - 1; r >= 0; --r) {
    const size_t at = static_cast<size_t>(row(ch.rot_channel[r])) * L;
    right_rotate(w, ch.rot_axis[r], sine + at, cosine + at);
  }
  if (parent && ch.rot_count == 0)
    copy_lanes(*parent_rotation, rot);
  else if (sk.axis_is_identity(b))
    copy_lanes(w, rot);
  else
    mul_const(w, sk.axis_inverse(b), rot);
}

// end = start + rot * d on every lane (as compute_pose associates it). The __restrict lets
// each step be one vector op; without it the parent's end is read again after every store.
template <class Mat, class Vec>
inline void bone_end(const Vec& __restrict start, const Mat& __restrict rot, const glm::dvec3 d,
                     Vec& __restrict end) {
  for (int r = 0; r < 3; ++r)
    for (int l = 0; l < L; ++l)
      end.v[r][l] = start.v[r][l] + rot.m[0 * 3 + r][l] * d.x + rot.m[1 * 3 + r][l] * d.y +
                    rot.m[2 * 3 + r][l] * d.z;
}

// Lane l of a lane matrix, as a glm matrix.
template <class Mat>
inline glm::dmat3 lane_matrix(const Mat& x, int l) {
  glm::dmat3 m;
  for (int e = 0; e < 9; ++e) m[e / 3][e % 3] = x.m[e][l];
  return m;
}

typedef double Pair __attribute__((vector_size(16)));
typedef double Quad __attribute__((vector_size(32)));

// A 4x4 transpose: d[j][i] = s[i][j] for four rows s[0..3] of four doubles each. Each register
// holds two elements of rows 0 and 2 (or 1 and 3): one in-lane unpack then gives a whole
// output row, without a shuffle across halves.
inline void transpose4(const double* s0, const double* s1, const double* s2, const double* s3,
                       double* d0, double* d1, double* d2, double* d3) {
  Pair a0, a1, a2, a3, b0, b1, b2, b3;
  std::memcpy(&a0, s0, sizeof a0);
  std::memcpy(&a2, s2, sizeof a2);
  std::memcpy(&a1, s1, sizeof a1);
  std::memcpy(&a3, s3, sizeof a3);
  std::memcpy(&b0, s0 + 2, sizeof b0);
  std::memcpy(&b2, s2 + 2, sizeof b2);
  std::memcpy(&b1, s1 + 2, sizeof b1);
  std::memcpy(&b3, s3 + 2, sizeof b3);
  const Quad x02 = __builtin_shufflevector(a0, a2, 0, 1, 2, 3);
  const Quad x13 = __builtin_shufflevector(a1, a3, 0, 1, 2, 3);
  const Quad z02 = __builtin_shufflevector(b0, b2, 0, 1, 2, 3);
  const Quad z13 = __builtin_shufflevector(b1, b3, 0, 1, 2, 3);
  const Quad y0 = __builtin_shufflevector(x02, x13, 0, 4, 2, 6);
  const Quad y1 = __builtin_shufflevector(x02, x13, 1, 5, 3, 7);
  const Quad y2 = __builtin_shufflevector(z02, z13, 0, 4, 2, 6);
  const Quad y3 = __builtin_shufflevector(z02, z13, 1, 5, 3, 7);
  std::memcpy(d0, &y0, sizeof y0);
  std::memcpy(d1, &y1, sizeof y1);
  std::memcpy(d2, &y2, sizeof y2);
  std::memcpy(d3, &y3, sizeof y3);
}

// Rows k..k+3 of lanes l..l+3 into o[l..l+3] + k.
inline void transpose_block(const double (*rows)[L], int k, int l, double* const* o) {
  transpose4(&rows[k][l], &rows[k + 1][l], &rows[k + 2][l], &rows[k + 3][l], o[l] + k, o[l + 1] + k,
             o[l + 2] + k, o[l + 3] + k);
}

// Rows 0..n-1 of `rows` (rows[k][lane]) into out[l][0..n-1] for lanes l < `lanes`: exact
// copies, reordered. Four rows of four lanes at a time are turned by one 4x4 transpose into
// four 32-byte stores, a quarter of the stores of one element at a time (one vector op per
// step with AVX2; two SSE2 ones on the baseline kernel); with all eight lanes, each block of
// rows is read once, whole cache lines.
inline void lanes_to_rows(const double (*rows)[L], int n, int lanes, double* const* out) {
  if (lanes == L) {
    int k = 0;
    for (; k + 3 < n; k += 4)
      for (int l = 0; l < L; l += 4) transpose_block(rows, k, l, out);
    for (; k < n; ++k)
      for (int l = 0; l < L; ++l) out[l][k] = rows[k][l];
    return;
  }
  int l = 0;
  for (; l + 3 < lanes; l += 4) {
    int k = 0;
    for (; k + 3 < n; k += 4) transpose_block(rows, k, l, out);
    for (; k < n; ++k)
      for (int i = 0; i < 4; ++i) out[l + i][k] = rows[k][l + i];
  }
  for (; l < lanes; ++l)
    for (int k = 0; k < n; ++k) out[l][k] = rows[k][l];
}

// The inverse: in[l][0..n-1] for every lane into rows[k][l], four by four.
inline void rows_to_lanes(const double* const* in, int n, double (*rows)[L]) {
  for (int l = 0; l < L; l += 4) {
    int k = 0;
    for (; k + 3 < n; k += 4)
      transpose4(in[l] + k, in[l + 1] + k, in[l + 2] + k, in[l + 3] + k, &rows[k][l],
                 &rows[k + 1][l], &rows[k + 2][l], &rows[k + 3][l]);
    for (; k < n; ++k)
      for (int i = 0; i < 4; ++i) rows[k][l + i] = in[l + i][k];
  }
}

}  // namespace

BatchPoser::BatchPoser(const Skeleton& skeleton)
    : skeleton_(skeleton),
      frame_(skeleton.bone_count()),
      rotation_(skeleton.bone_count()),
      end_(skeleton.bone_count()),
      start_(skeleton.bone_count()),
      angle_(static_cast<size_t>(skeleton.channel_count()) * L),
      sine_(angle_.size()),
      cosine_(angle_.size()),
      level_(simd_level()) {
  // The rotation channels as runs of consecutive channels: only their rows take sines and
  // cosines (a CMU skeleton: one run, every channel but the root's translation).
  std::vector<bool> rotation(skeleton.channel_count(), false);
  for (int b = 0; b < skeleton.bone_count(); ++b)
    for (int r = 0; r < skeleton.channels(b).rot_count; ++r)
      rotation[skeleton.channels(b).rot_channel[r]] = true;
  for (int ch = 0; ch < skeleton.channel_count(); ++ch) {
    if (!rotation[ch]) continue;
    if (rotation_rows_.empty() || rotation_rows_.back().second != ch)
      rotation_rows_.emplace_back(ch, ch + 1);
    else
      ++rotation_rows_.back().second;
  }
}

void BatchPoser::run(const Motion& motion, int first, int count, Pose* out) {
  for (int done = 0; done < count; done += L) {
    int lanes = count - done < L ? count - done : L;
    run_lanes(motion, first + done, lanes, out + done);
  }
}

// The kernel for each SIMD level: `flatten` inlines the whole body (and its helpers) into each,
// so each is compiled for its own instructions.
__attribute__((flatten)) void BatchPoser::lanes_baseline(const Motion& motion, int first, int lanes,
                                                         Pose* out) {
  pose_lanes(motion, first, lanes, out);
}
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"), flatten)) void BatchPoser::lanes_avx2(const Motion& motion,
                                                                     int first, int lanes,
                                                                     Pose* out) {
  pose_lanes(motion, first, lanes, out);
}
__attribute__((target("avx512f,avx512dq,avx512vl"), flatten)) void BatchPoser::lanes_avx512(
    const Motion& motion, int first, int lanes, Pose* out) {
  pose_lanes(motion, first, lanes, out);
}
#else
void BatchPoser::lanes_avx2(const Motion& motion, int first, int lanes, Pose* out) {
  lanes_baseline(motion, first, lanes, out);
}
void BatchPoser::lanes_avx512(const Motion& motion, int first, int lanes, Pose* out) {
  lanes_baseline(motion, first, lanes, out);
}
#endif

void BatchPoser::run_lanes(const Motion& motion, int first, int lanes, Pose* out) {
  switch (level_) {
    case SimdLevel::avx512:
      return lanes_avx512(motion, first, lanes, out);
    case SimdLevel::avx2:
      return lanes_avx2(motion, first, lanes, out);
    case SimdLevel::baseline:
      return lanes_baseline(motion, first, lanes, out);
  }
}

inline void BatchPoser::pose_lanes(const Motion& motion, int first, int lanes, Pose* out) {
  const Skeleton& sk = skeleton_;
  const int cc = sk.channel_count();
  const double scale = motion.angle_scale();
  // Channel values lane by lane; missing lanes repeat the last frame.
  const double* in[L];
  for (int l = 0; l < L; ++l) in[l] = motion.frame(first + (l < lanes ? l : lanes - 1));
  rows_to_lanes(in, cc, reinterpret_cast<double(*)[L]>(angle_.data()));
  for (const auto& [begin, end] : rotation_rows_)
    fast_sincos_batch(&angle_[static_cast<size_t>(begin) * L], scale, (end - begin) * L,
                      &sine_[static_cast<size_t>(begin) * L],
                      &cosine_[static_cast<size_t>(begin) * L]);

  for (int b = 0; b < sk.bone_count(); ++b) {
    const BoneChannels& ch = sk.channels(b);
    const int p = sk.parent(b);
    Mat& w = frame_[b];
    Mat& rot = rotation_[b];
    const bool root = p == kNoParent;
    frame_and_rotation_lanes(
        sk, b, root ? nullptr : &frame_[p], root ? nullptr : &rotation_[p], sine_.data(),
        cosine_.data(), [](int channel) { return channel; }, w, rot);

    Vec& end = end_[b];
    if (p == kNoParent) {
      const glm::dvec3& base = sk.root_position();
      for (int a = 0; a < 3; ++a)
        for (int l = 0; l < L; ++l)
          end.v[a][l] = ch.trans_channel[a] >= 0
                            ? angle_[static_cast<size_t>(ch.trans_channel[a]) * L + l]
                            : base[a];
      start_[b] = end;
      continue;
    }
    const bool moves = ch.length_channel >= 0 || ch.trans_channel[0] >= 0 ||
                       ch.trans_channel[1] >= 0 || ch.trans_channel[2] >= 0;
    if (moves) {
      // Rare dofs: per lane, exactly as compute_pose does them.
      for (int l = 0; l < L; ++l) {
        const glm::dmat3 rp = lane_matrix(rotation_[p], l), r = lane_matrix(rot, l);
        glm::dvec3 start(end_[p].v[0][l], end_[p].v[1][l], end_[p].v[2][l]);
        glm::dvec3 t(0.0);
        for (int a = 0; a < 3; ++a)
          if (ch.trans_channel[a] >= 0)
            t[a] = angle_[static_cast<size_t>(ch.trans_channel[a]) * L + l];
        start += rp * (sk.axis(b) * t);
        double length = sk.length(b);
        if (ch.length_channel >= 0)
          length += angle_[static_cast<size_t>(ch.length_channel) * L + l];
        glm::dvec3 e = start + r * (sk.direction(b) * length);
        for (int a = 0; a < 3; ++a) {
          end.v[a][l] = e[a];
          start_[b].v[a][l] = start[a];
        }
      }
      continue;
    }
    start_[b] = end_[p];
    bone_end(end_[p], rot, sk.direction(b) * sk.length(b), end);
  }

  // Lanes back to one Pose per frame. Mat and Vec hold whole rows of kLanes doubles with no
  // padding, so each array is one block of rows (bone b's element e at row b * 9 + e); doing
  // it four bones at a time, while their rows are in the first-level cache, measured no faster.
  static_assert(sizeof(Mat) == 9 * sizeof(double[L]) && sizeof(Vec) == 3 * sizeof(double[L]));
  const int n = sk.bone_count();
  double* o[L];
  const auto to_poses = [&](const double(*rows)[L], int row_count, auto member) {
    for (int l = 0; l < lanes; ++l) o[l] = member(out[l]);
    lanes_to_rows(rows, row_count, lanes, o);
  };
  to_poses(frame_[0].m, n * 9, [](Pose& p) { return &p.frame[0][0][0]; });
  to_poses(rotation_[0].m, n * 9, [](Pose& p) { return &p.rotation[0][0][0]; });
  to_poses(start_[0].v, n * 3, [](Pose& p) { return &p.start[0][0]; });
  to_poses(end_[0].v, n * 3, [](Pose& p) { return &p.end[0][0]; });
}

ChainBatchPoser::ChainBatchPoser(const Skeleton& skeleton, std::vector<int> chain)
    : skeleton_(skeleton),
      chain_(std::move(chain)),
      parent_(chain_.size(), -1),
      slot_(skeleton.channel_count(), -1),
      bone_(chain_.size()),
      out_(chain_.size() * L),
      level_(simd_level()) {
  const auto read = [&](int channel) {
    if (channel < 0 || slot_[channel] >= 0) return;
    slot_[channel] = static_cast<int>(channels_.size());
    channels_.push_back(channel);
  };
  for (std::size_t k = 0; k < chain_.size(); ++k) {
    const int b = chain_[k];
    const int p = skeleton.parent(b);
    if (p == kNoParent) {
      valid_ = valid_ && k == 0;
    } else {
      for (std::size_t j = 0; j < k; ++j)
        if (chain_[j] == p) parent_[k] = static_cast<int>(j);
      valid_ = valid_ && parent_[k] >= 0;
    }
    for (int r = 0; r < skeleton.channels(b).rot_count; ++r)
      read(skeleton.channels(b).rot_channel[r]);
  }
  // The rotation channels first: only their rows take sines and cosines.
  rotation_rows_ = static_cast<int>(channels_.size());
  for (int b : chain_) {
    const BoneChannels& ch = skeleton.channels(b);
    for (int a = 0; a < 3; ++a) read(ch.trans_channel[a]);
    read(ch.length_channel);
  }
  angle_.resize(channels_.size() * L);
  sine_.resize(angle_.size());
  cosine_.resize(angle_.size());
}

const BonePose* ChainBatchPoser::pose_of(const Motion& motion, int f) {
  if (!valid_ || chain_.empty() || f < 0 || f >= motion.frame_count()) return nullptr;
  if (&motion != ran_motion_ || f < ran_first_ || f >= ran_first_ + ran_count_)
    run(motion, f, std::min(L, motion.frame_count() - f));
  return frame(f - ran_first_);
}

void ChainBatchPoser::run(const Motion& motion, int first, int count) {
  if (!valid_ || count <= 0 || chain_.empty()) return;
  const int lanes = count < L ? count : L;
  ran_motion_ = &motion;
  ran_first_ = first;
  ran_count_ = lanes;
  switch (level_) {
    case SimdLevel::avx512:
      return lanes_avx512(motion, first, lanes);
    case SimdLevel::avx2:
      return lanes_avx2(motion, first, lanes);
    case SimdLevel::baseline:
      return lanes_baseline(motion, first, lanes);
  }
}

__attribute__((flatten)) void ChainBatchPoser::lanes_baseline(const Motion& motion, int first,
                                                              int lanes) {
  pose_lanes(motion, first, lanes);
}
#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"), flatten)) void ChainBatchPoser::lanes_avx2(const Motion& motion,
                                                                          int first, int lanes) {
  pose_lanes(motion, first, lanes);
}
__attribute__((target("avx512f,avx512dq,avx512vl"), flatten)) void ChainBatchPoser::lanes_avx512(
    const Motion& motion, int first, int lanes) {
  pose_lanes(motion, first, lanes);
}
#else
void ChainBatchPoser::lanes_avx2(const Motion& motion, int first, int lanes) {
  lanes_baseline(motion, first, lanes);
}
void ChainBatchPoser::lanes_avx512(const Motion& motion, int first, int lanes) {
  lanes_baseline(motion, first, lanes);
}
#endif

// compute_chain_pose()'s operations, in its order, on every lane: each sum is associated as
// glm associates it (a matrix times a vector: ((x + y) + z), then added to the start), so the
// bits are its bits.
inline void ChainBatchPoser::pose_lanes(const Motion& motion, int first, int lanes) {
  const Skeleton& sk = skeleton_;
  const double scale = motion.angle_scale();
  const int n = static_cast<int>(channels_.size());
  for (int l = 0; l < L; ++l) {
    const double* v = motion.frame(first + (l < lanes ? l : lanes - 1));
    for (int i = 0; i < n; ++i) angle_[static_cast<size_t>(i) * L + l] = v[channels_[i]];
  }
  fast_sincos_batch(angle_.data(), scale, rotation_rows_ * L, sine_.data(), cosine_.data());
  const auto value = [&](int channel, int l) {
    return angle_[static_cast<size_t>(slot_[channel]) * L + l];
  };

  const int count = static_cast<int>(chain_.size());
  for (int k = 0; k < count; ++k) {
    const int b = chain_[k];
    const int pk = parent_[k];
    const BoneChannels& ch = sk.channels(b);
    BoneLanes& bone = bone_[k];
    Mat& w = bone.frame;
    Mat& rot = bone.rotation;
    frame_and_rotation_lanes(
        sk, b, pk < 0 ? nullptr : &bone_[pk].frame, pk < 0 ? nullptr : &bone_[pk].rotation,
        sine_.data(), cosine_.data(), [&](int channel) { return slot_[channel]; }, w, rot);

    Vec& start = bone.start;
    Vec& end = bone.end;
    if (pk < 0) {
      const glm::dvec3& base = sk.root_position();
      for (int a = 0; a < 3; ++a)
        for (int l = 0; l < L; ++l)
          start.v[a][l] = end.v[a][l] =
              ch.trans_channel[a] >= 0 ? value(ch.trans_channel[a], l) : base[a];
      continue;
    }
    if (!ch.moves) {
      const glm::dvec3& d = sk.bone_vector(b);
      for (int r = 0; r < 3; ++r)
        for (int l = 0; l < L; ++l) {
          const double s = bone_[pk].end.v[r][l];
          start.v[r][l] = s;
          end.v[r][l] = s + (rot.m[0 * 3 + r][l] * d.x + rot.m[1 * 3 + r][l] * d.y +
                             rot.m[2 * 3 + r][l] * d.z);
        }
      continue;
    }
    // Translation or length dofs (rare): per lane, exactly as compute_chain_pose.
    for (int l = 0; l < L; ++l) {
      const glm::dmat3 rp = lane_matrix(bone_[pk].rotation, l), r = lane_matrix(rot, l);
      const Vec& pe = bone_[pk].end;
      glm::dvec3 s(pe.v[0][l], pe.v[1][l], pe.v[2][l]);
      double length = sk.length(b);
      if (ch.length_channel >= 0) length += value(ch.length_channel, l);
      if (ch.trans_channel[0] >= 0 || ch.trans_channel[1] >= 0 || ch.trans_channel[2] >= 0) {
        glm::dvec3 t(0.0);
        for (int a = 0; a < 3; ++a)
          if (ch.trans_channel[a] >= 0) t[a] = value(ch.trans_channel[a], l);
        s += rp * (sk.axis(b) * t);
      }
      const glm::dvec3 e = s + r * (sk.direction(b) * length);
      for (int a = 0; a < 3; ++a) {
        start.v[a][l] = s[a];
        end.v[a][l] = e[a];
      }
    }
  }

  // Lanes back to one BonePose per frame and bone: a bone's 24 rows are its BonePose's 24
  // doubles, so BatchPoser's 4x4 transposes write them whole.
  static_assert(sizeof(BonePose) == 24 * sizeof(double), "BonePose: 9 + 9 + 3 + 3 doubles");
  static_assert(sizeof(BoneLanes) == 24 * sizeof(double[L]), "BoneLanes: 24 rows, no padding");
  double* o[L];
  for (int k = 0; k < count; ++k) {
    for (int l = 0; l < lanes; ++l) o[l] = &out_[static_cast<size_t>(l) * count + k].rotation[0][0];
    lanes_to_rows(bone_[k].rotation.m, 24, lanes, o);
  }
}

}  // namespace glance
