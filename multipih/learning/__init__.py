"""multipih.learning: Gaussian mixtures (K by BIC), fast GMR and the compliant component set.

Numpy in, numpy out; fitted state is plain arrays. Notation (Stage 3 of the paper):
ξ = (f_x [N], f_z [N], m_y [N·m], ω_y [rad/s]); inputs ξ^I = ξ[(0, 1, 2)], output ξ^O = ξ[(3,)];
h_k = p(k | ξ^I) (Eq. 13); S = the compliant (contact mode 2) components; s_p = Σ_{k∈S} h_k.

Typical use::

    fit = fit_gmm(demos, rng=0)                 # K by BIC
    gmr = GMR(fit.model)                        # precomputed once
    groups = select_compliant_set(fit.model)    # K-means on the centres, S
    omega_y, h = gmr.predict(wrench_fx_fz_my)   # one control step
    use_gmr = s_p(h, groups) < rng.random()
"""

from multipih.learning.gmm import FORMAT_TAG, FORMAT_VERSION, GaussianMixtureModel, GMMFit, fit_gmm
from multipih.learning.gmr import GMR
from multipih.learning.grouping import ComponentGroups, GroupingConfig, s_p, select_compliant_set

__all__ = [
    "FORMAT_TAG",
    "FORMAT_VERSION",
    "GMR",
    "ComponentGroups",
    "GMMFit",
    "GaussianMixtureModel",
    "GroupingConfig",
    "fit_gmm",
    "s_p",
    "select_compliant_set",
]
