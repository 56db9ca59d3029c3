"""Random parameter samples: the distributions of a study file, correlated through a
Gaussian copula, and SALib's Saltelli samples for Sobol indices.

Each chunk of a Monte Carlo study draws its own samples from a generator seeded by
(seed, chunk index), so a chunk's samples, and hence its results, do not depend on where or
in which order the chunks run.
"""

import numpy as np
from scipy import stats

from shimmy_drake.studies.schema import Distribution, MonteCarlo, Sensitivity


def from_scores(spec: Distribution, z: np.ndarray) -> np.ndarray:
    """Values of one distribution from standard normal scores ``z`` (inverse transform)."""
    if spec.distribution == "normal":
        return spec.mean + spec.std * z
    if spec.distribution == "lognormal":
        # Mean m and std s of the value: ln X ~ N(mu, w^2), w^2 = ln(1 + s^2/m^2),
        # mu = ln m - w^2 / 2.
        w2 = np.log1p((spec.std / spec.mean) ** 2)
        return np.exp(np.log(spec.mean) - 0.5 * w2 + np.sqrt(w2) * z)
    if spec.distribution == "uniform":
        return spec.low + (spec.high - spec.low) * stats.norm.cdf(z)
    a, b = (spec.low - spec.mean) / spec.std, (spec.high - spec.mean) / spec.std
    return stats.truncnorm.ppf(stats.norm.cdf(z), a, b, loc=spec.mean, scale=spec.std)


def correlation_matrix(settings: MonteCarlo) -> np.ndarray:
    """The correlation matrix of the normal scores, in the order of ``parameters``."""
    names = list(settings.parameters)
    matrix = np.eye(len(names))
    for pair in settings.correlations:
        i, j = (names.index(k) for k in pair.keys)
        matrix[i, j] = matrix[j, i] = pair.coefficient
    return matrix


def monte_carlo_chunk(settings: MonteCarlo, chunk: int, factor: np.ndarray) -> dict:
    """The samples of chunk ``chunk`` (key -> values); ``factor``: the Cholesky factor of
    :func:`correlation_matrix`."""
    start = chunk * settings.chunk
    count = min(settings.chunk, settings.samples - start)
    generator = np.random.default_rng([settings.seed, chunk])
    z = generator.standard_normal((count, len(settings.parameters))) @ factor.T
    return {key: from_scores(spec, z[:, k])
            for k, (key, spec) in enumerate(settings.parameters.items())}


def cholesky(matrix: np.ndarray, source: str) -> np.ndarray:
    """The Cholesky factor, or an error when the correlations are not positive definite."""
    from shimmy_drake.errors import ShimmyError

    try:
        return np.linalg.cholesky(matrix)
    except np.linalg.LinAlgError as error:
        raise ShimmyError(f"{source}: key 'monte_carlo.correlations': the correlation matrix "
                          "is not positive definite") from error


def salib_problem(settings: Sensitivity) -> dict:
    """SALib's problem: names, and the bounds and kind of each distribution."""
    kinds = {"normal": "norm", "uniform": "unif", "lognormal": "lognorm",
             "truncated": "truncnorm"}
    bounds = []
    for spec in settings.parameters.values():
        if spec.distribution == "normal":
            bounds.append([spec.mean, spec.std])
        elif spec.distribution == "uniform":
            bounds.append([spec.low, spec.high])
        elif spec.distribution == "lognormal":  # SALib: mean and std of ln X
            w2 = float(np.log1p((spec.std / spec.mean) ** 2))
            bounds.append([float(np.log(spec.mean)) - 0.5 * w2, float(np.sqrt(w2))])
        else:
            bounds.append([spec.low, spec.high, spec.mean, spec.std])
    return {"num_vars": len(bounds), "names": list(settings.parameters), "bounds": bounds,
            "dists": [kinds[s.distribution] for s in settings.parameters.values()]}


def saltelli(settings: Sensitivity) -> np.ndarray:
    """SALib's Sobol sequence samples (first and total order): N (k + 2) rows."""
    from SALib.sample import sobol

    return sobol.sample(salib_problem(settings), settings.base_samples,
                        calc_second_order=False, seed=settings.seed)
