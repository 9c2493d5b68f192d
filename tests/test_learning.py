"""Tests for multipih.learning: GMM by BIC, GMR (against the gmr package), grouping, files."""

from __future__ import annotations

import zipfile

import gmr
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import multipih.learning as learning
from multipih.exceptions import ConfigError, DataFormatError, NotFittedError
from multipih.learning import (
    GMR,
    ComponentGroups,
    GaussianMixtureModel,
    GroupingConfig,
    fit_gmm,
    s_p,
    select_compliant_set,
)

IN, OUT = (0, 1, 2), (3,)

# The paper's Table II centres for set Q1 (f_x, f_z, m_y, ω_y); S = {G3, G4, G7}.
TABLE_II_MEANS = np.array(
    [
        [3.42, 4.36, -0.12, 9.4e-3],
        [-3.52, 5.15, -0.016, -8.4e-3],
        [-0.702, 4.66, 0.11, 0.058],
        [0.72, 4.24, -0.071, -1.1e-3],
        [2.45, 4.98, 0.033, 0.274],
        [-2.50, 5.50, -3.7e-3, -0.343],
        [0.032, 5.33, -0.021, 5.1e-5],
    ]
)
TABLE_II_PRIORS = np.array([0.135, 0.134, 0.072, 0.06, 0.174, 0.192, 0.234])


def random_spd(rng: np.random.Generator, d: int, scale: float = 1.0) -> np.ndarray:
    a = rng.normal(size=(d, d))
    return scale * (a @ a.T / d + 0.3 * np.eye(d))


def random_model(seed: int, k: int = 7, d: int = 4) -> GaussianMixtureModel:
    rng = np.random.default_rng(seed)
    w = rng.uniform(0.2, 1.0, size=k)
    return GaussianMixtureModel(
        w / w.sum(),
        rng.normal(scale=3.0, size=(k, d)),
        np.stack([random_spd(rng, d) for _ in range(k)]),
    )


def as_gmr(model: GaussianMixtureModel) -> gmr.GMM:
    return gmr.GMM(
        n_components=model.n_components,
        priors=model.weights,
        means=model.means,
        covariances=model.covariances,
    )


def separated_mixture(k: int, seed: int, n_per: int = 150) -> np.ndarray:
    rng = np.random.default_rng(seed)
    centres = 12.0 * np.eye(4)[:k] - 6.0  # corners of a simplex, >= 12·√2 apart
    return np.concatenate(
        [rng.multivariate_normal(c, random_spd(rng, 4, 0.5), size=n_per) for c in centres]
    )


@pytest.fixture(scope="session")
def fitted7() -> learning.GMMFit:
    """A K = 7 mixture fitted to Table-II-like demonstration data."""
    rng = np.random.default_rng(7)
    scale = np.array([0.4, 0.3, 0.03, 0.03])
    X = np.concatenate(
        [
            rng.normal(m, scale, size=(int(2000 * p), 4))
            for m, p in zip(TABLE_II_MEANS, TABLE_II_PRIORS, strict=True)
        ]
    )
    return fit_gmm(X, k_range=[7], rng=1, n_init=2)


# --- GMM and BIC --------------------------------------------------------------------------------


@pytest.mark.parametrize(("k_true", "seed"), [(2, 11), (3, 12), (4, 13)])
def test_bic_picks_the_true_number_of_components(k_true: int, seed: int) -> None:
    X = separated_mixture(k_true, seed)
    fit = fit_gmm(X, k_range=range(1, 7), rng=seed, n_init=2)
    assert fit.k == k_true, f"seed {seed}: BIC curve {fit.bic}"
    assert fit.k_values.tolist() == list(range(1, 7))
    assert fit.bic.shape == (6,)
    assert int(np.argmin(fit.bic)) == k_true - 1
    assert fit.n_samples == X.shape[0]


def test_fit_is_reproducible_for_a_seed_and_a_generator() -> None:
    X = separated_mixture(3, 5)
    a = fit_gmm(X, k_range=range(2, 5), rng=42)
    b = fit_gmm(X, k_range=range(2, 5), rng=np.random.default_rng(42))
    np.testing.assert_array_equal(a.bic, b.bic)
    np.testing.assert_array_equal(a.model.means, b.model.means)


def test_fitted_model_recovers_the_true_means() -> None:
    X = separated_mixture(3, 21, n_per=400)
    fit = fit_gmm(X, k_range=[3], rng=0)
    got = fit.model.means[np.argsort(fit.model.means[:, 0])]
    want = (12.0 * np.eye(4)[:3] - 6.0)[np.argsort((12.0 * np.eye(4)[:3] - 6.0)[:, 0])]
    np.testing.assert_allclose(got, want, atol=0.2)
    np.testing.assert_allclose(fit.model.weights, 1 / 3, atol=1e-6)


@pytest.mark.parametrize("cov_type", ["tied", "diag", "spherical"])
def test_other_covariance_types_come_back_as_full_matrices(cov_type: str) -> None:
    fit = fit_gmm(separated_mixture(2, 3), k_range=[2], rng=0, covariance_type=cov_type)  # type: ignore[arg-type]
    assert fit.model.covariances.shape == (2, 4, 4)


def test_more_components_than_samples_is_refused_like_gmr() -> None:
    X = np.random.default_rng(0).normal(size=(8, 4))
    with pytest.raises(DataFormatError, match=r"More components \(12\) than samples \(8\)"):
        fit_gmm(X, k_range=range(1, 13), rng=0)


@pytest.mark.parametrize(
    ("X", "match"),
    [
        (np.zeros(10), "2-D array"),
        (np.zeros((0, 4)), "2-D array"),
        (np.array([[0.0, np.nan]] * 10), "NaN or inf in 10 row"),
        ("abc", "numeric array"),
    ],
)
def test_fit_rejects_bad_samples(X: object, match: str) -> None:
    with pytest.raises(DataFormatError, match=match):
        fit_gmm(X, k_range=[1], rng=0)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"k_range": []}, "at least one"),
        ({"k_range": [0, 1]}, "ints >= 1"),
        ({"k_range": [2, 2]}, "distinct"),
        ({"rng": 1.5}, "Generator or an int"),
        ({"covariance_type": "banana"}, "covariance_type"),
        ({"reg_covar": -1.0}, "reg_covar"),
        ({"n_init": 0}, "n_init"),
    ],
)
def test_fit_rejects_bad_options(kwargs: dict[str, object], match: str) -> None:
    args: dict[str, object] = {"k_range": [1], "rng": 0} | kwargs
    with pytest.raises(ConfigError, match=match):
        fit_gmm(np.zeros((20, 2)) + np.arange(20)[:, None], **args)  # type: ignore[arg-type]


def test_model_validates_its_arrays() -> None:
    eye = np.eye(2)[None]
    with pytest.raises(ConfigError, match="sum of 1"):
        GaussianMixtureModel([0.5], [[0.0, 0.0]], eye)
    with pytest.raises(ConfigError, match=r"covariances: expected shape \(1, 2, 2\)"):
        GaussianMixtureModel([1.0], [[0.0, 0.0]], np.eye(3)[None])
    with pytest.raises(ConfigError, match=r"means: expected shape \(2, D\)"):
        GaussianMixtureModel([0.5, 0.5], [[0.0, 0.0]], eye)
    with pytest.raises(ConfigError, match=r"positive definite matrices, components \[0\]"):
        GaussianMixtureModel([1.0], [[0.0, 0.0]], np.array([[[1.0, 2.0], [2.0, 1.0]]]))
    with pytest.raises(ConfigError, match="symmetric"):
        GaussianMixtureModel([1.0], [[0.0, 0.0]], np.array([[[1.0, 0.5], [0.0, 1.0]]]))
    with pytest.raises(ConfigError, match="finite"):
        GaussianMixtureModel([1.0], [[np.nan, 0.0]], eye)
    with pytest.raises(ConfigError, match=">= 0"):
        GaussianMixtureModel([1.5, -0.5], [[0.0], [1.0]], np.ones((2, 1, 1)))


def test_model_arrays_are_read_only_copies() -> None:
    w = np.array([1.0])
    m = GaussianMixtureModel(w, [[0.0]], [[[1.0]]])
    w[0] = 7.0
    assert m.weights[0] == 1.0
    with pytest.raises(ValueError, match="read-only"):
        m.means[0, 0] = 1.0


def test_unfitted_sklearn_estimator_gives_not_fitted_error() -> None:
    from sklearn.mixture import GaussianMixture

    with pytest.raises(NotFittedError, match="not fitted"):
        GaussianMixtureModel.from_sklearn(GaussianMixture(2))


def test_pdf_and_responsibilities_match_gmr() -> None:
    model = random_model(3)
    X = np.random.default_rng(4).normal(scale=3.0, size=(50, 4))
    ref = as_gmr(model)
    np.testing.assert_allclose(model.pdf(X), ref.to_probability_density(X), rtol=1e-9)
    np.testing.assert_allclose(
        np.exp(model.log_responsibilities(X)), ref.to_responsibilities(X), rtol=1e-9, atol=1e-12
    )


def test_samples_have_the_mixture_mean_and_covariance() -> None:
    model = random_model(5, k=3, d=2)
    Y = model.sample(40_000, np.random.default_rng(6))
    mean = model.weights @ model.means
    second = np.einsum("k,kij->ij", model.weights, model.covariances) + np.einsum(
        "k,ki,kj->ij", model.weights, model.means, model.means
    )
    np.testing.assert_allclose(Y.mean(axis=0), mean, atol=0.05)
    np.testing.assert_allclose(np.cov(Y.T, bias=True), second - np.outer(mean, mean), atol=0.15)


def test_model_rejects_bad_query_points() -> None:
    model = random_model(1)
    with pytest.raises(DataFormatError, match=r"expected shape \(n, 4\)"):
        model.pdf(np.zeros((3, 2)))
    with pytest.raises(DataFormatError, match="finite"):
        model.pdf([np.nan, 0, 0, 0])


# --- files --------------------------------------------------------------------------------------


def test_save_load_round_trip_is_exact(tmp_path) -> None:
    model = random_model(8)
    path = model.save(tmp_path / "q1.gmm")
    assert path == tmp_path / "q1.gmm" and path.exists()
    back = GaussianMixtureModel.load(path)
    for name in ("weights", "means", "covariances"):
        np.testing.assert_array_equal(getattr(back, name), getattr(model, name))


def test_loading_a_truncated_file_names_the_problem(tmp_path) -> None:
    path = random_model(8).save(tmp_path / "m.npz")
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(DataFormatError, match=r"truncated or not an \.npz file"):
        GaussianMixtureModel.load(path)


def test_loading_a_foreign_or_missing_file_names_the_problem(tmp_path) -> None:
    np.savez(tmp_path / "other.npz", x=np.zeros(3))
    with pytest.raises(DataFormatError, match="not a multipih GMM file"):
        GaussianMixtureModel.load(tmp_path / "other.npz")
    np.savez(tmp_path / "tag.npz", format=np.array("someone.else"))
    with pytest.raises(DataFormatError, match=r"'someone\.else'"):
        GaussianMixtureModel.load(tmp_path / "tag.npz")
    (tmp_path / "text.npz").write_text("hello")
    with pytest.raises(DataFormatError, match=r"text\.npz"):
        GaussianMixtureModel.load(tmp_path / "text.npz")
    np.save(tmp_path / "single.npy", np.zeros(3))
    with pytest.raises(DataFormatError, match=r"single \.npy array"):
        GaussianMixtureModel.load(tmp_path / "single.npy")
    with pytest.raises(DataFormatError, match="no such file"):
        GaussianMixtureModel.load(tmp_path / "absent.npz")


def _write(path, **arrays) -> None:
    base = {
        "format": np.array(learning.FORMAT_TAG),
        "version": np.array(learning.FORMAT_VERSION),
        "weights": np.array([0.5, 0.5]),
        "means": np.zeros((2, 3)),
        "covariances": np.stack([np.eye(3)] * 2),
    }
    base.update(arrays)
    np.savez(path, **{k: v for k, v in base.items() if v is not None})


@pytest.mark.parametrize(
    ("override", "match"),
    [
        ({"means": None}, r"missing key\(s\) \['means'\]"),
        ({"covariances": np.stack([np.eye(2)] * 2)}, r"covariances: expected shape \(2, 3, 3\)"),
        ({"means": np.zeros((3, 3))}, r"means: expected shape \(2, D\)"),
        ({"weights": np.array([0.5, 0.6])}, "weights: expected a sum of 1"),
        ({"version": np.array(99)}, "unsupported GMM file version 99"),
    ],
)
def test_loading_a_malformed_file_names_what_is_wrong(tmp_path, override, match) -> None:
    path = tmp_path / "bad.npz"
    _write(path, **override)
    with pytest.raises(DataFormatError, match=match):
        GaussianMixtureModel.load(path)


def test_a_good_hand_written_file_loads(tmp_path) -> None:
    _write(tmp_path / "ok.npz")
    assert GaussianMixtureModel.load(tmp_path / "ok.npz").n_components == 2
    assert zipfile.is_zipfile(tmp_path / "ok.npz")


# --- GMR ----------------------------------------------------------------------------------------


def linear_data(seed: int, n_clusters: int, n: int = 3000, noise: float = 0.01):
    rng = np.random.default_rng(seed)
    A = np.array([[0.5, -1.0, 2.0]])
    b = np.array([0.3])
    centres = rng.normal(scale=4.0, size=(n_clusters, 3))
    Xin = np.concatenate([rng.normal(c, 1.0, size=(n // n_clusters, 3)) for c in centres])
    y = Xin @ A.T + b + rng.normal(scale=noise, size=(Xin.shape[0], 1))
    return np.hstack([Xin, y]), A, b, Xin


@pytest.mark.parametrize("k", [1, 3])
def test_gmr_recovers_a_linear_map(k: int) -> None:
    X, A, b, Xin = linear_data(seed=30 + k, n_clusters=k)
    reg = GMR(fit_gmm(X, k_range=[k], rng=0).model, IN, OUT)
    Y, H = reg.predict_batch(Xin[:200])
    np.testing.assert_allclose(Y, Xin[:200] @ A.T + b, atol=0.01)
    np.testing.assert_allclose(H.sum(axis=1), 1.0, rtol=1e-12)
    y1, _ = reg.predict(Xin[0])
    np.testing.assert_allclose(y1, Xin[0] @ A.T + b, atol=0.01)


def test_gmr_is_exact_when_every_component_shares_the_linear_map() -> None:
    rng = np.random.default_rng(9)
    A, b = np.array([[1.5, -0.2, 0.7]]), np.array([-2.0])
    covs, means = [], []
    for _ in range(5):
        s = random_spd(rng, 3)
        mu = rng.normal(scale=3.0, size=3)
        covs.append(np.block([[s, s @ A.T], [A @ s, A @ s @ A.T + 0.01]]))
        means.append(np.concatenate([mu, A @ mu + b]))
    reg = GMR(GaussianMixtureModel(np.full(5, 0.2), np.array(means), np.array(covs)))
    for x in rng.normal(scale=5.0, size=(20, 3)):
        np.testing.assert_allclose(reg.predict(x)[0], A @ x + b, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(reg.conditional_covariances, 0.01, rtol=1e-8)


def test_gmr_matches_the_gmr_package_on_a_fitted_model(fitted7) -> None:
    model = fitted7.model
    assert model.n_components == 7
    reg = GMR(model, IN, OUT)
    ref = as_gmr(model)
    rng = np.random.default_rng(10)
    Xq = np.concatenate([model.sample(200, rng)[:, :3], rng.normal(scale=4.0, size=(50, 3))])
    want = ref.predict(np.array(IN), Xq)
    got_b, h_b = reg.predict_batch(Xq)
    np.testing.assert_allclose(got_b, want, rtol=1e-9, atol=1e-12)
    for x, w in zip(Xq, want, strict=True):
        y, h = reg.predict(x)
        np.testing.assert_allclose(y, w, rtol=1e-9, atol=1e-12)
        cond = ref.condition(np.array(IN), x)
        np.testing.assert_allclose(h, cond.priors, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(h_b, reg.responsibilities(Xq), rtol=0, atol=0)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), k=st.integers(1, 8))
def test_gmr_matches_the_gmr_package_on_random_models(seed: int, k: int) -> None:
    model = random_model(seed, k=k)
    reg, ref = GMR(model), as_gmr(model)
    x = np.random.default_rng(seed + 1).normal(scale=3.0, size=3)
    y, h = reg.predict(x)
    cond = ref.condition(np.array(IN), x)
    np.testing.assert_allclose(y, ref.predict(np.array(IN), x[None])[0], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(h, cond.priors, rtol=1e-9, atol=1e-12)
    mine = reg.condition(x)
    np.testing.assert_allclose(mine.means, cond.means, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(mine.covariances, cond.covariances, rtol=1e-9, atol=1e-12)


def test_gmr_with_other_index_sets_matches_the_gmr_package() -> None:
    model = random_model(12, k=4, d=5)
    reg, ref = GMR(model, in_idx=(3, 0), out_idx=(1, 2, 4)), as_gmr(model)
    X = np.random.default_rng(1).normal(size=(30, 2))
    np.testing.assert_allclose(reg.predict_batch(X)[0], ref.predict([3, 0], X), rtol=1e-9)


def test_responsibilities_stay_finite_far_from_the_data(fitted7) -> None:
    reg = GMR(fitted7.model)
    for x in ([1e3, -1e3, 50.0], [-400.0, 0.0, 0.0]):
        y, h = reg.predict(np.array(x))
        assert np.all(np.isfinite(y)) and np.all(np.isfinite(h))
        assert h.sum() == pytest.approx(1.0, abs=1e-12)


def test_conditional_samples_have_the_conditional_mean_and_variance(fitted7) -> None:
    reg = GMR(fitted7.model)
    x = np.array([1.5, 4.8, 0.0])  # between a mode-1 and a mode-2 component
    cond = reg.condition(x)
    mean = float(cond.weights @ cond.means[:, 0])
    var = float(cond.weights @ (cond.covariances[:, 0, 0] + cond.means[:, 0] ** 2)) - mean**2
    draws = reg.sample_conditional(x, np.random.default_rng(13), size=40_000)[:, 0]
    se = np.sqrt(var / draws.size)
    assert abs(draws.mean() - mean) < 5 * se
    assert abs(draws.var() / var - 1.0) < 0.05
    assert mean == pytest.approx(float(reg.predict(x)[0][0]), rel=1e-12)
    one = reg.sample_conditional(x, 3)
    assert one.shape == (1,)


def test_gmr_rejects_bad_inputs(fitted7) -> None:
    reg = GMR(fitted7.model)
    with pytest.raises(DataFormatError, match=r"x_in: expected shape \(3,\), got shape \(4,\)"):
        reg.predict(np.zeros(4))
    with pytest.raises(DataFormatError, match=r"expected shape \(3,\), got shape \(1, 3\)"):
        reg.predict(np.zeros((1, 3)))
    for bad in ([np.nan, 0.0, 0.0], [np.inf, 0.0, 0.0], [-np.inf, np.inf, 0.0]):
        with pytest.raises(DataFormatError, match="finite"):
            reg.predict(bad)
    with pytest.raises(DataFormatError, match=r"expected shape \(n, 3\)"):
        reg.predict_batch(np.zeros(3))
    with pytest.raises(DataFormatError, match=r"rows \[1\]"):
        reg.predict_batch([[0.0, 0.0, 0.0], [0.0, np.nan, 0.0]])


def test_gmr_rejects_bad_construction(fitted7) -> None:
    with pytest.raises(NotFittedError, match="fitted"):
        GMR(None)  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="GaussianMixtureModel"):
        GMR(np.zeros(3))  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="disjoint"):
        GMR(fitted7, in_idx=(0, 1, 3), out_idx=(3,))
    with pytest.raises(ConfigError, match=r"in \[0, 3\]"):
        GMR(fitted7, in_idx=(0, 1, 4))
    with pytest.raises(ConfigError, match="ints"):
        GMR(fitted7, in_idx=(0.5,))


def test_gmr_predict_returns_fresh_arrays(fitted7) -> None:
    reg = GMR(fitted7.model)
    y1, h1 = reg.predict(np.zeros(3))
    y1[:] = 99.0
    h1[:] = 99.0
    y2, h2 = reg.predict(np.zeros(3))
    assert y2[0] != 99.0 and h2[0] != 99.0


# --- grouping -----------------------------------------------------------------------------------


def symmetric_model(c: float = 3.0) -> GaussianMixtureModel:
    """Seven components in (f_x, ω_y): two at −c, two at +c, three near 0."""
    fx = np.array([-c, -c * 0.9, 0.1, -0.05, 0.0, c * 0.9, c])
    wy = 0.1 * fx + np.array([0.0, 0.01, -0.01, 0.0, 0.02, -0.01, 0.0])
    means = np.column_stack([fx, np.full(7, 5.0), 0.01 * fx, wy])
    return GaussianMixtureModel(np.full(7, 1 / 7), means, np.stack([np.eye(4) * 0.1] * 7))


def test_compliant_set_is_the_cluster_nearest_the_origin() -> None:
    groups = select_compliant_set(symmetric_model())
    assert isinstance(groups, ComponentGroups)
    assert groups.S.tolist() == [2, 3, 4]
    assert groups.unanimous
    assert len(set(groups.labels.tolist())) == 3
    assert groups.labels[0] == groups.labels[1] and groups.labels[5] == groups.labels[6]
    np.testing.assert_array_equal(groups.mask, [0, 0, 1, 1, 1, 0, 0])


def test_prior_weighting_keeps_a_tiny_outlier_from_setting_the_scale() -> None:
    base = symmetric_model()
    # an eighth component far out in f_x with a negligible prior (a transient in the data)
    means = np.vstack([base.means, [40.0, 5.0, 2.0, 0.5]])
    w = np.append(np.full(7, (1 - 1e-4) / 7), 1e-4)
    model = GaussianMixtureModel(w, means, np.stack([np.eye(4) * 0.1] * 8))
    plain = select_compliant_set(model, GroupingConfig(standardize=True))
    weighted = select_compliant_set(model, GroupingConfig(standardize=True, weight_by_prior=True))
    assert weighted.S.tolist() == [2, 3, 4]
    assert plain.S.tolist() != [2, 3, 4]  # the outlier stretches the scale: all centres lump
    # uniform priors: weighting changes nothing
    same = select_compliant_set(base, GroupingConfig(weight_by_prior=True))
    assert same.S.tolist() == select_compliant_set(base).S.tolist()


def test_compliant_set_reproduces_table_ii_of_the_paper() -> None:
    model = GaussianMixtureModel(
        TABLE_II_PRIORS / TABLE_II_PRIORS.sum(), TABLE_II_MEANS, np.stack([np.eye(4)] * 7)
    )
    groups = select_compliant_set(model)
    assert groups.S.tolist() == [2, 3, 6]  # G3, G4, G7
    c = groups.centroids[groups.compliant_group]
    assert c[0] == pytest.approx(0.0167, abs=1e-4)  # the paper's 0.0167 N
    assert c[3] == pytest.approx(0.019, abs=1e-3)  # and 0.019 rad/s


def test_grouping_is_deterministic_for_a_seed() -> None:
    model = random_model(20, k=9)
    a = select_compliant_set(model, GroupingConfig(seed=3))
    b = select_compliant_set(model, GroupingConfig(seed=3))
    np.testing.assert_array_equal(a.labels, b.labels)


def test_fewer_components_than_groups_makes_each_its_own_group() -> None:
    two = GaussianMixtureModel(
        [0.5, 0.5], [[3.0, 5.0, 0.0, 0.3], [0.1, 5.0, 0.0, 0.01]], np.stack([np.eye(4)] * 2)
    )
    g = select_compliant_set(two)
    assert g.labels.tolist() == [0, 1] and g.S.tolist() == [1]
    one = GaussianMixtureModel([1.0], [[3.0, 5.0, 0.0, 0.3]], np.eye(4)[None])
    g1 = select_compliant_set(one)
    assert g1.S.tolist() == [0] and g1.s_p(np.array([1.0])) == 1.0


def test_s_p_sums_the_responsibilities_of_s(fitted7) -> None:
    reg = GMR(fitted7.model)
    groups = select_compliant_set(fitted7.model)
    _, h = reg.predict(np.array([0.0, 5.3, 0.0]))
    want = float(h[groups.S].sum())
    assert s_p(h, groups.S) == pytest.approx(want, rel=1e-12)
    assert s_p(h, groups) == pytest.approx(want, rel=1e-12)
    assert groups.s_p(h) == pytest.approx(want, rel=1e-12)
    assert want > 0.5  # the input sits on the compliant component near the origin
    H = reg.responsibilities(np.array([[0.0, 5.3, 0.0], [3.4, 4.4, -0.1]]))
    np.testing.assert_allclose(s_p(H, groups), H[:, groups.S].sum(axis=1))
    assert s_p(h, np.array([], dtype=int)) == 0.0


def test_s_p_and_grouping_reject_bad_input(fitted7) -> None:
    with pytest.raises(DataFormatError, match=r"S: expected indices in \[0, 6\]"):
        s_p(np.full(7, 1 / 7), [0, 7])
    groups = select_compliant_set(fitted7.model)
    with pytest.raises(DataFormatError, match=r"h: expected shape \(7,\)"):
        s_p(np.ones(3), groups)
    with pytest.raises(ConfigError, match="criterion_dims"):
        select_compliant_set(fitted7.model, GroupingConfig(criterion_dims=(0, 4)))
    with pytest.raises(ConfigError, match="n_groups"):
        GroupingConfig(n_groups=0)
    with pytest.raises(ConfigError, match="criterion_dims"):
        GroupingConfig(criterion_dims=[0, 3])  # type: ignore[arg-type]


def test_public_api_is_explicit() -> None:
    ns: dict[str, object] = {}
    exec("from multipih.learning import *", ns)
    assert set(learning.__all__) <= set(ns)
    assert "np" not in ns
