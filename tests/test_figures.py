"""Time-history figures: phases shaded with a legend of their names, the mean power, the clipped spike.

Truth: the result's own phase records and set powers.
"""

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

import tetherwing as tw
from tetherwing.plotting.figures import FIGURES, _draw


def _axes(result, name):
    fig = Figure()
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    _draw(ax, result.timeseries, name, result)
    return ax


def test_every_time_history_shades_and_names_its_phases(rrs_one_set):
    names = list(dict.fromkeys(p.name for p in rrs_one_set.phases))
    timed = [n for n, spec in FIGURES.items() if spec[0] == "t_s" and n != "electrical_power"]
    assert "alpha" in timed
    for name in timed:
        ax = _axes(rrs_one_set, name)
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
        assert all(n in legend for n in names), (name, legend)
        bands = [p for p in ax.patches if p.get_alpha() and p.get_alpha() < 0.2]
        assert len(bands) >= len(rrs_one_set.phases) - 1 or name == "power_detail", name


def test_power_figure_clips_the_retraction_and_draws_the_mean(rrs_one_set):
    ax = _axes(rrs_one_set, "power")
    p = rrs_one_set.timeseries["power_W"]
    assert p.max() > 1e5 and ax.get_ylim()[1] < 5e3  # the spike no longer sets the scale
    notes = [t.get_text() for t in ax.texts]
    assert any(f"clipped: peak {p.max():.4g} W" in n and "retraction" in n for n in notes), notes
    mean = [c for c in ax.collections if "mean power" in str(c.get_label())]
    seg = rrs_one_set.segments[0]
    assert len(mean) == 1 and np.isclose(mean[0].get_segments()[0][0][1], seg.average_power_accurate_W)
    boom = tw.run(tw.load_preset("boom-fixed").with_updates({"cycles": 2}))
    ax = _axes(boom, "power")
    assert not ax.texts and ax.get_ylim()[1] >= boom.timeseries["power_W"].max()  # nothing to clip
