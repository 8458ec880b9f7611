// The sign each joint's value takes in a mirrored posture, derived from the kinematics.
//
// A mirrored or periodic step ends in the mirror image of its start: the new stance leg takes the
// old swing leg's posture and the other way round, reflected in the sagittal plane (M the
// reflection y -> -y). Swapping the left and right joints' values (the pairing,
// frontend/mirror_pairs.hpp) is not enough in 3-D: a reflection turns a rotation about an axis
// in the sagittal plane (roll about x, yaw about z) the other way, while a pitch about y keeps
// its sense. Which way a joint turns also depends on how its URDF states the axis, so the signs
// come from the chain itself, not from names: the mirrored posture S q, (S q)_i = s_i q_m(i),
// must give the mirror image of the tip pose,
//   pose(S q) = M pose(q)^-1 M,
// and at q = 0 the derivative of the right side with respect to q_j equals s_m(j) times that of
// pose at the mirrored joint m(j). Each s is +1 or -1, whichever matches (central differences);
// a joint for which neither matches does not move as the mirror image of its partner.
#pragma once

#include <string>
#include <vector>

#include "frontend/model.hpp"

namespace safemotion {

/// The signs s_i for PARTNER (an involution of the chain's joints). Throws std::invalid_argument
/// naming the joint and its partner when neither sign matches, or when a pair's signs differ (the
/// map S must be its own inverse).
std::vector<int> mirror_signs(const Model& model, const std::vector<int>& partner);

/// How far the chain is from a mirror image of itself under (PARTNER, SIGN): the largest
/// position (metres) and rotation-matrix entry (about radians) deviation of pose(S q) from
/// M pose(q)^-1 M over sample postures within the joint limits.
struct MirrorDeviation {
  double position = 0.0, rotation = 0.0;
};
MirrorDeviation mirror_deviation(const Model& model, const std::vector<int>& partner,
                                 const std::vector<int>& sign);

/// COUNT postures drawn uniformly within the joint limits (or [-1, 1]), the same every run.
std::vector<std::vector<double>> sample_postures(const Model& model, int count);

/// S q: joint i takes SIGN[i] times the value of joint PARTNER[i].
std::vector<double> mirrored_posture(const std::vector<double>& q, const std::vector<int>& partner,
                                     const std::vector<int>& sign);

}  // namespace safemotion
