"""What every figure shares: the colour cycle."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def colours() -> list[str]:
    return plt.rcParams["axes.prop_cycle"].by_key()["color"]


def label_bode_column(axes, column: int, title: str, magnitude_label: str) -> None:
    """Titles, labels and grids of one column of a 2-row Bode figure (magnitude above,
    phase [deg] below, frequency [Hz])."""
    axes[0, column].set_title(title)
    axes[0, column].set_ylabel(magnitude_label)
    axes[1, column].set_ylabel("phase [deg]")
    axes[1, column].set_xlabel("frequency [Hz]")
    for row in range(2):
        axes[row, column].grid(True, which="both", alpha=0.3)
