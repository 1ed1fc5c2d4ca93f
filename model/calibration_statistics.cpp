#include "model/calibration_statistics.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <limits>

namespace ankle {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string percent(double share) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g %%", 100 * share);
    return buf;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

std::string label(const CalibratedParameter& p) { return p.ligament + "." + p.name; }

// Why p is or is not identifiable; sets p.identifiable.
void judge(CalibratedParameter& p, double unseen_share, int dof, const CalibrationSettings& s) {
    const std::string unit = p.unit == "-" ? "" : " " + p.unit;
    if (!(unseen_share <= kUnseenShare)) {
        p.identifiable = false;
        p.identifiability = "not identifiable: the curves hardly see it (" + percent(unseen_share) +
                            " of its weight lies in directions of the Fisher matrix seen over 3000 times less than the "
                            "best-seen one): other values fit as well";
        return;
    }
    if (!std::isfinite(p.standard_error)) {
        p.identifiable = false;
        p.identifiability = dof > 0 ? "not identifiable: its standard error is undefined"
                                    : "not identifiable: no observation is left over the unknowns to estimate the "
                                      "noise (give sd_deg, or more points)";
        return;
    }
    const double relative =
        p.value != 0 ? p.standard_error / std::abs(p.value) : std::numeric_limits<double>::infinity();
    const std::string se =
        "its standard error, " + number(p.standard_error) + unit + ", is " + percent(relative) + " of its value";
    p.identifiable = relative <= s.max_relative_standard_error;
    p.identifiability = p.identifiable
                            ? "identifiable: " + se
                            : "not identifiable: " + se + " (above the " + percent(s.max_relative_standard_error) +
                                  " that counts as identified): the curves allow a wide range";
}

}  // namespace

// The steps follow one another on shared matrices (the decompositions, the pseudo-inverse
// over the seen directions, the judgement per parameter): kept in one function.
void fitStatistics(CalibrationResult& out, bool weighted, bool variance_known, const CalibrationSettings& settings) {
    const Eigen::MatrixXd& J = out.jacobian;
    const int nx = static_cast<int>(J.cols());
    const int np = static_cast<int>(out.parameters.size());
    out.fisher = J.transpose() * J;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(out.fisher);
    out.fisher_eigenvalues = eig.eigenvalues();
    out.fisher_eigenvectors = eig.eigenvectors();
    const double lmax = nx > 0 ? out.fisher_eigenvalues.maxCoeff() : 0;
    const double lmin = nx > 0 ? out.fisher_eigenvalues.minCoeff() : 0;
    out.condition_number = lmin > 0 ? lmax / lmin : std::numeric_limits<double>::infinity();
    // Identifiability in relative parameters (each scaled by its start; an offset, whose
    // start is 0, in degrees), which does not depend on the units when slack lengths and
    // law parameters are fitted together.
    Eigen::VectorXd scale = Eigen::VectorXd::Ones(nx);
    for (int j = 0; j < np; ++j)
        scale[j] = std::abs(out.parameters[j].start) > 0 ? std::abs(out.parameters[j].start) : 1;
    const Eigen::MatrixXd relative = scale.asDiagonal() * out.fisher * scale.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> rel(relative);
    out.relative_fisher_eigenvalues = rel.eigenvalues();
    out.relative_fisher_eigenvectors = rel.eigenvectors();
    const double rmax = nx > 0 ? rel.eigenvalues().maxCoeff() : 0;
    const double rmin = nx > 0 ? rel.eigenvalues().minCoeff() : 0;
    out.relative_condition_number = rmin > 0 ? rmax / rmin : std::numeric_limits<double>::infinity();
    // The inverse, back in the parameters' units, over every direction with λ > 0: a
    // parameter with a small share in a barely seen direction is uncertain by share/λ, and
    // leaving that direction out would understate its error (an offset and the slack lengths
    // that move the rest alike make such a direction).
    Eigen::MatrixXd inverse = Eigen::MatrixXd::Zero(nx, nx);
    std::vector<bool> unseen(nx, false);
    for (int k = 0; k < nx; ++k) {
        const double l = rel.eigenvalues()[k];
        unseen[k] = !(l > kUnseenEigenvalue * rmax && l > 0);
        if (l > 0) inverse += rel.eigenvectors().col(k) * rel.eigenvectors().col(k).transpose() / l;
    }
    inverse = scale.asDiagonal() * inverse * scale.asDiagonal();
    const int dof = out.observations - nx;
    const double ssr = weighted ? out.weighted_ssr : out.ssr_deg2;
    const double sigma2 = variance_known ? 1.0 : dof > 0 ? ssr / dof : kNaN;
    for (int j = 0; j < nx; ++j) {
        double share = 0;
        for (int k = 0; k < nx; ++k)
            if (unseen[k]) share += rel.eigenvectors()(j, k) * rel.eigenvectors()(j, k);
        const bool seen = share <= kUnseenShare && rmax > 0;
        const double per_deg = seen ? std::sqrt(inverse(j, j)) : kNaN;
        const double se = seen ? std::sqrt(sigma2 * inverse(j, j)) : kNaN;
        if (j >= np) {
            out.offsets[j - np].standard_error = se;
            continue;
        }
        CalibratedParameter& p = out.parameters[j];
        p.standard_error_per_deg = per_deg;
        p.standard_error = se;
        judge(p, rmax > 0 ? share : 1.0, dof, settings);
    }
    out.identifiability = identifiabilityVerdict(out);
}

std::string identifiabilityVerdict(const CalibrationResult& out) {
    std::string yes, no;
    int identified = 0;
    for (const CalibratedParameter& p : out.parameters) {
        std::string& list = p.identifiable ? yes : no;
        list += (list.empty() ? "" : ", ") + label(p);
        identified += p.identifiable;
    }
    const int n = static_cast<int>(out.parameters.size());
    std::string s =
        "the curves identify " + std::to_string(identified) + " of the " + std::to_string(n) + " parameters fitted";
    int unseen_offsets = 0;
    for (const CalibratedOffset& o : out.offsets) unseen_offsets += !std::isfinite(o.standard_error);
    if (unseen_offsets > 0)
        s += "; " + std::to_string(unseen_offsets) + " of the " + std::to_string(out.offsets.size()) +
             " offsets are not determined (a zero that trades off against parameters moving the rest)";
    if (identified == n) return s;
    s += identified > 0 ? " (" + yes + "); " : "; ";
    s += "they do not identify " + no +
         ": the values written for these are one fit among many about as good, not a measurement (a curve "
         "in another direction, or fewer parameters, may identify them)";
    return s;
}

}  // namespace ankle
