"""Write the analysts' notebooks under examples/ from the cells below (outputs empty: the tests
execute them, tests/docs/test_notebooks.py).

    python scripts/make_notebooks.py
"""

from __future__ import annotations

from pathlib import Path

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

ROOT = Path(__file__).resolve().parent.parent

NOTEBOOKS = {
    "pitches-as-dataframes.ipynb": [
        ("md", "# Pitches as DataFrames\n\nA pitch simulated, its path as a pandas DataFrame, an ensemble of "
               "noisy realisations as another, and the video inline. Run from the repository's root "
               "(`jupyter lab examples/`; the `pandas` extra)."),
        ("code", "import ballthrow\nimport matplotlib.pyplot as plt\n\n"
                 "pitch = ballthrow.load_pitch(\"four-seam\")\n"
                 "traj = ballthrow.simulate(pitch, seed=1)\n"
                 "frame = traj.to_frame()\nframe.attrs[\"units\"]"),
        ("code", "frame[[\"t\", \"x\", \"y\", \"z\", \"vy\"]].iloc[::50]"),
        ("md", "Speed along the way (m/s), from the velocity columns:"),
        ("code", "frame[\"speed\"] = (frame.vx**2 + frame.vy**2 + frame.vz**2) ** 0.5\n"
                 "ax = frame.plot(x=\"t\", y=\"speed\", legend=False)\nax.set_xlabel(\"t (s)\"); ax.set_ylabel(\"speed (m/s)\")\n"
                 "assert frame.speed.iloc[-1] < frame.speed.iloc[0]  # the air slows it"),
        ("md", "## An ensemble\n\n`ensemble_frame` runs N realisations on the compiled engine, one row each "
               "(plate_x / plate_z in feet, as Statcast's)."),
        ("code", "from ballthrow.frames import ensemble_frame\n\n"
                 "ens = ensemble_frame(ballthrow.load_pitch(\"wild-wind\"), 500, seed=1)\n"
                 "ens.groupby(\"call\").size()"),
        ("code", "ax = ens.plot.scatter(x=\"plate_x\", y=\"plate_z\", c=ens.call.map({\"strike\": \"C3\", \"ball\": \"C0\"}), s=4)\n"
                 "ax.set_aspect(\"equal\"); ax.set_title(\"wild-wind: where 500 pitches crossed the plate (ft)\")"),
        ("md", "## The video, inline\n\n`ballthrow.show` renders and returns a video that Jupyter plays."),
        ("code", "ballthrow.show(\"four-seam\", size=(320, 180), fps=30)"),
    ],
    "statcast-day.ipynb": [
        ("md", "# A Statcast day, replayed\n\nThe taken pitches of one game of 2020-09-03 "
               "(`data/statcast/small_request.csv`) through the simulated umpire, compared with the real calls."),
        ("code", "import pandas as pd\nfrom ballthrow.baseball import statcast\n\n"
                 "day = pd.read_csv(\"../data/statcast/small_request.csv\", index_col=0)\n"
                 "taken = day[(day.home_team == \"KC\") & day.description.isin([\"called_strike\", \"ball\"])]\n"
                 "len(taken)"),
        ("code", "calls = statcast.replay_frame(taken, workers=2)\n"
                 "calls[\"real\"] = taken.description.map({\"called_strike\": \"strike\", \"ball\": \"ball\"})\n"
                 "calls[\"agree\"] = calls.call == calls.real\ncalls.head()"),
        ("code", "by_type = calls.groupby(\"pitch_type\").agree.agg([\"mean\", \"size\"])\n"
                 "assert calls.agree.mean() > 0.8\nby_type"),
        ("md", "Our plate crossing against Statcast's (feet):"),
        ("code", "ax = calls.plot.scatter(x=\"statcast_plate_x\", y=\"plate_x\", s=6)\n"
                 "ax.set_xlabel(\"Statcast plate_x (ft)\"); ax.set_ylabel(\"simulated plate_x (ft)\")\n"
                 "(calls.plate_x - calls.statcast_plate_x).abs().median()"),
    ],
}


def main() -> None:
    for name, cells in NOTEBOOKS.items():
        nb = new_notebook(cells=[new_markdown_cell(src) if kind == "md" else new_code_cell(src) for kind, src in cells])
        nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
        nbformat.write(nb, ROOT / "examples" / name)
        print(f"wrote examples/{name}")


if __name__ == "__main__":
    main()
