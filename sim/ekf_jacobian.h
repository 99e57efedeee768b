#pragma once
// Linearisation of the snake model for the EKF (paper Sec. V: "the state is estimated by the EKF").
//
// Continuous time (paper eqs. 2-5):
//   η = [q; q̇],  η̇ = f(η) + B(η) τ = [q̇; q̈],  q̈ = H(q)⁻¹ (E τ − h(q, q̇)).
//   Differentiating H q̈ + h = E τ at fixed τ gives H dq̈ + d(H q̈₀) + dh = 0 with q̈₀ held at its value, so
//     A = ∂η̇/∂η = [ 0              I           ]
//                 [ −H⁻¹ ∂r/∂q     −H⁻¹ ∂r/∂q̇  ],     r(q, q̇) = H(q) q̈₀ + h(q, q̇)   (inverse dynamics).
//   r costs O(n): H(q) q̈₀ = J_qq̄ᵀ [Σ_i A_iᵀ m (A_i J_qq̄ q̈₀) + J θ̈] (link accelerations without the
//   centrifugal part, then the same backward sums as h in sim/snake_dynamics.h), and ∂r/∂η has two
//   implementations that the tests check against each other and against finite differences:
//
//   kAnalytic (default, O(n²) in doubles). With ω = θ̇, α = θ̈ = S q̈₀, c_ik = 2l (k < i), l (k = i), 0 (k > i):
//     ṗ_i = ṗ_h − Σ_k c_ik ê_k ω_k,   p̈_i = p̈_h + Σ_k c_ik (−ê_k α_k + e_k ω_k²),   g_i = m p̈_i − F_i,
//     F_i = f_t(v_t) e_i + f_n(v_n) ê_i,  v_t = e_i·ṗ_i, v_n = ê_i·ṗ_i,  f(v) = −c v − m g μ tanh(v / v_reg),
//     r̄_p = Σ_i g_i,  r̄_θk = −ê_k·G_k + J α_k + c_θ ω_k,  G_k = Σ_i c_ik g_i,  r = J_qq̄ᵀ r̄.
//   Using de/dθ = ê, dê/dθ = −e, D_i = ∂F_i/∂ṗ_i = f_t' e_i e_iᵀ + f_n' ê_i ê_iᵀ and
//   F_i^θ = ∂F_i/∂θ_i at fixed ṗ_i = (f_t' v_n − f_n) e_i + (f_t − f_n' v_t) ê_i:
//     ∂g_i/∂θ_j = c_ij [m (e_j α_j + ê_j ω_j²) − D_i e_j ω_j] − δ_ij F_i^θ,
//     ∂g_i/∂ω_j = c_ij [2 m e_j ω_j + D_i ê_j],   ∂g_i/∂ṗ_h = −D_i,
//     ∂r̄_θk/∂θ_j = δ_kj e_k·G_k − ê_k·∂G_k/∂θ_j,   ∂r̄_θk/∂ω_j = −ê_k·∂G_k/∂ω_j + δ_kj c_θ,
//   with the sums over i done as suffix sums; finally rows ← Sᵀ (J_qq̄ᵀ), columns ← S (θ = S [θ_1; φ],
//   ω = S [θ̇_1; φ̇]: ∂/∂q_{2+j} = Σ_{i≥j} ∂/∂θ_i).
//   kAutoDiff (reference). Forward-mode AD (Eigen AutoDiffScalar) of r through the templated BiasForces in
//     the 2n + 2 directions θ_1, φ, q̇ (r does not depend on x_h, y_h): O(n²) operations on AD scalars, with
//     derivative vectors of fixed maximum size up to n = 31. LineariseEtaDot costs 9 µs (AutoDiff) vs 5.5 µs
//     (analytic) at n = 10 and 125 µs vs 16 µs at n = 20, where the ~100 KB of AD temporaries make glibc
//     return heap to the OS and fault it back in on every call.
//   Coulomb friction enters through its tanh regularisation (FrictionParams::v_reg), so A is smooth but
//   steep (slope μ m g / v_reg) near zero slip.
//
// Discrete time over one control period T_c, split into s equal substeps h = T_c / s (τ held):
//   Φ(η) = RK4 of η̇ over the substeps (the same integrator as ModelPlant), and F = ∂Φ/∂η either
//   kEuler:  F = Π_j (I + h A(η_j)),  η_j the substep start states   (one A per substep)
//   kRk4:    F = exact derivative of the RK4 map, per substep
//            K1 = A(η), K2 = A(η₂)(I + h/2 K1), K3 = A(η₃)(I + h/2 K2), K4 = A(η₄)(I + h K3),
//            F_j = I + h/6 (K1 + 2K2 + 2K3 + K4)                   (four A per substep)
#include <Eigen/Core>

#include "sim/rk4.h"
#include "sim/robot.h"
#include "sim/small_cholesky.h"
#include "sim/snake_dynamics.h"

namespace snakesim {

// H(q) a in O(n) without forming H (a: a generalised acceleration, held constant).
template <typename T>
VecX<T> InertiaTimes(const RobotParams& rp, const VecX<T>& q, const Eigen::VectorXd& a) {
  using std::cos;
  using std::sin;
  const int n = static_cast<int>(q.size()) - 2;
  const double m = rp.m, l = rp.l;
  const VecX<T> th = LinkAngles<T>(q);
  const Eigen::VectorXd thdd = LinkAngles<double>(a);  // θ̈ = S [θ̈_1; φ̈] (linear, so LinkAngles applies)
  VecX<T> c(n), s(n);
  for (int i = 0; i < n; ++i) {
    c(i) = cos(th(i));
    s(i) = sin(th(i));
  }
  // g_i = m (p̈_h + G_i θ̈) = m (p̈_h − 2l Σ_{k<i} ê_k θ̈_k − l ê_i θ̈_i), ê = [−s, c]
  Eigen::Matrix<T, 2, Eigen::Dynamic> g(2, n);
  // Accumulators start from 0·θ_1 rather than T(0) so that AutoDiff scalars carry full-size derivative
  // vectors from the start (an empty one trips Eigen's size assertions in debug builds).
  const T zero = 0. * q(2);
  T ux = zero + a(0), uy = zero + a(1);
  for (int i = 0; i < n; ++i) {
    g(0, i) = m * (ux + l * s(i) * thdd(i));
    g(1, i) = m * (uy - l * c(i) * thdd(i));
    ux += 2. * l * s(i) * thdd(i);
    uy -= 2. * l * c(i) * thdd(i);
  }
  VecX<T> out(n + 2), hth(n);
  T sx = zero, sy = zero;  // Σ_{i>k} g_i
  for (int k = n - 1; k >= 0; --k) {
    hth(k) = -l * (-s(k) * (2. * sx + g(0, k)) + c(k) * (2. * sy + g(1, k))) + rp.J * thdd(k);
    sx += g(0, k);
    sy += g(1, k);
  }
  for (int k = n - 2; k >= 0; --k) hth(k) += hth(k + 1);  // Sᵀ
  out(0) = sx;
  out(1) = sy;
  out.tail(n) = hth;
  return out;
}

// η̇ = f(η) + B(η) τ = [q̇; q̈] into out, with the caller's storage (qdd: q̈); no linearisation.
void EtaDotInto(const RobotParams& robot, const FrictionParams& friction, const Eigen::VectorXd& eta,
                const Eigen::VectorXd& tau, DynamicsWorkspace& w, Eigen::VectorXd& qdd, Eigen::VectorXd& out);

enum class JacobianMethod { kAnalytic, kAutoDiff };

// η̇ and its linearisation at (η, τ).
struct EtaDotLinearisation {
  Eigen::VectorXd eta_dot;  // f(η) + B(η) τ
  Eigen::MatrixXd A;        // ∂η̇/∂η, 2k × 2k (k = n + 2)
  Eigen::MatrixXd B;        // B(η) = [0; H⁻¹E], 2k × (n − 1); empty unless asked for
};

EtaDotLinearisation LineariseEtaDot(const RobotParams& robot, const FrictionParams& friction,
                                    const Eigen::VectorXd& eta, const Eigen::VectorXd& tau,
                                    bool with_B = false, JacobianMethod method = JacobianMethod::kAnalytic);

// Storage of the analytic ∂r/∂(θ_1, φ, q̇) (ekf_jacobian.cpp), kept by the caller.
struct ResidualWorkspace {
  Eigen::VectorXd th, om, al;
  Eigen::Matrix2Xd e, en, g, S_th, S_om;
  Eigen::MatrixXd dg_th, dg_om, dg_v;
};
// Storage of LineariseEtaDotInto, kept by the caller between calls: with kAnalytic nothing is allocated
// once it is sized (the AutoDiff reference allocates its derivative vectors).
struct LinearisationWorkspace {
  Eigen::VectorXd q, qd, rhs, qdd;
  LinkTrig<double> tr;
  BiasWorkspace<double> bias;
  Eigen::MatrixXd Hq, dr, X, E;
  SmallCholesky H;
  ResidualWorkspace residual;
};
// LineariseEtaDot into out with the caller's storage (out.B is left empty unless with_B).
void LineariseEtaDotInto(const RobotParams& robot, const FrictionParams& friction, const Eigen::VectorXd& eta,
                         const Eigen::VectorXd& tau, bool with_B, JacobianMethod method,
                         LinearisationWorkspace& w, EtaDotLinearisation& out);

// ∂η̇/∂η at (η, τ) (the A block above).
Eigen::MatrixXd JacobianOfEtaDot(const RobotParams& robot, const FrictionParams& friction,
                                 const Eigen::VectorXd& eta, const Eigen::VectorXd& tau,
                                 JacobianMethod method = JacobianMethod::kAnalytic);

enum class TransitionJacobian {
  kEuler,  // F = Π (I + h A): one A per substep, O(h²) error in F
  kRk4,    // exact derivative of the RK4 step: four A per substep
};

struct DiscreteTransition {
  Eigen::VectorXd eta;  // Φ(η)
  Eigen::MatrixXd F;    // ∂Φ/∂η
  Eigen::MatrixXd B;    // B(η) at the start state (for the process noise)
  // When F = I + h A (kEuler in one substep, the EKF's usual case): A's bottom block rows [A_21 A_22]
  // (k × 2k; its top rows are [0 I]) and h, from which F P Fᵀ takes half the operations of the dense
  // product (ExtendedKalmanFilter::predict_second_order). Empty otherwise.
  Eigen::MatrixXd A_bottom;
  double h = 0.;
};

// One control period T_c in `substeps` RK4 steps under constant τ, with F as chosen.
DiscreteTransition PropagateEta(const RobotParams& robot, const FrictionParams& friction,
                                const Eigen::VectorXd& eta, const Eigen::VectorXd& tau, double T_c,
                                int substeps, TransitionJacobian kind,
                                JacobianMethod method = JacobianMethod::kAnalytic);

// Storage of PropagateEtaInto, kept by the caller (the EKF) between calls: for kEuler with kAnalytic
// nothing is allocated once it is sized, so a prediction step does no heap traffic (kRk4 still allocates).
struct PropagationWorkspace {
  EtaDotLinearisation l1;
  LinearisationWorkspace linearisation;
  DynamicsWorkspace dynamics;  // shared by the RK4 stages
  Rk4Stages rk4;               // the RK4 stages (sim/rk4.h)
  Eigen::VectorXd qdd;
  Eigen::MatrixXd Fj, FF;
};
// The RK4 stages of η̇ (sim/rk4.h) after k1 = η̇(x), into w.rk4. x must not be w.rk4.stage.
void EtaDotRk4StagesInto(const RobotParams& robot, const FrictionParams& friction, const Eigen::VectorXd& x,
                         const Eigen::VectorXd& tau, double h, const Eigen::VectorXd& k1,
                         PropagationWorkspace& w);
// PropagateEta into out with the caller's storage.
void PropagateEtaInto(const RobotParams& robot, const FrictionParams& friction, const Eigen::VectorXd& eta,
                      const Eigen::VectorXd& tau, double T_c, int substeps, TransitionJacobian kind,
                      JacobianMethod method, PropagationWorkspace& w, DiscreteTransition& out);

}  // namespace snakesim
