"""What every figure shares: the colour cycle."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def colours() -> list[str]:
    return plt.rcParams["axes.prop_cycle"].by_key()["color"]
