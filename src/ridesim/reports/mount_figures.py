"""The Bode-style figure of a mount, as a mount supplier gives it: dynamic stiffness and loss
angle against frequency, the closed form as a line and the MuJoCo rig as points."""
from __future__ import annotations


def plot(path, sweep: dict, title: str) -> None:
    """``sweep``: ridesim.powertrain.sweep's dict (Hz, N/mm, deg)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ridesim import files

    f = sweep["frequency_hz"]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    top.semilogx(f, sweep["dynamic_stiffness_n_per_mm"], color="C0", label="closed form")
    top.semilogx(f, sweep["rig_dynamic_stiffness_n_per_mm"], "o", color="C1", ms=4, mfc="none", label="MuJoCo rig")
    top.set_ylabel("dynamic stiffness |K*| (N/mm)")
    top.legend(fontsize=8)
    bottom.semilogx(f, sweep["loss_angle_deg"], color="C0")
    bottom.semilogx(f, sweep["rig_loss_angle_deg"], "o", color="C1", ms=4, mfc="none")
    bottom.set_ylabel("loss angle (deg)")
    bottom.set_xlabel("frequency (Hz)")
    for ax in (top, bottom):
        ax.grid(alpha=0.3, which="both")
    fig.suptitle(title)
    fig.tight_layout()
    files.save_figure(fig, path, dpi=110)
