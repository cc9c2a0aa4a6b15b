"""The shared figure helpers of seaload.plotting."""

import numpy as np
import xarray as xr

from seaload import plotting


def _curve(scale):
    omega = np.linspace(0.2, 2.0, 10)
    return xr.DataArray(scale * np.sin(omega), coords={"omega": omega}, dims="omega",
                        attrs={"long_name": "Heave", "units": "m/m"})


def test_shared_legend_explains_every_line_once_outside_the_panels():
    fig, axes = plotting.figure(1, 2)
    plotting.line(axes[0], _curve(1.0), "omega", method="3D")
    plotting.line(axes[0], _curve(0.9), "omega", method="strip")
    plotting.line(axes[1], _curve(0.8), "omega", method="3D")
    plotting.line(axes[1], _curve(0.7), "omega", method="Morison")
    axes[1].legend()                              # a panel legend that would cover curves
    legend = plotting.shared_legend(fig, axes)
    assert [t.get_text() for t in legend.get_texts()] == ["3D", "strip", "Morison"]
    assert all(ax.get_legend() is None for ax in axes)
    # drawn below every panel: the legend's top edge lies under the lowest axes' bottom edge
    fig.canvas.draw()
    box = legend.get_window_extent()
    assert box.y1 <= min(ax.get_window_extent().y0 for ax in axes)


def test_shared_legend_without_labels_is_none():
    fig, ax = plotting.figure()
    ax.plot([0, 1], [0, 1])
    assert plotting.shared_legend(fig, ax) is None


def test_round_off_panel_is_drawn_as_zero_and_methods_use_one_vocabulary():
    from seaload.plotting import curve_panels

    big = xr.concat([_curve(1.0), _curve(0.8)], dim=xr.DataArray(["far_field", "near_field"], dims="drift_method"))
    tiny = 1e-9 * big                               # a component that vanishes by symmetry: solver round-off
    fig, axes = curve_panels([("f1", big), ("f6", tiny)], x="omega", style="drift_method", ncols=2)
    assert axes[1].get_title() == "f6 = 0 (round-off)" and axes[0].get_title() == "f1"
    assert all(np.all(line.get_ydata() == 0) for line in axes[1].get_lines())
    assert not any(np.all(line.get_ydata() == 0) for line in axes[0].get_lines())
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["far field", "near field"]
