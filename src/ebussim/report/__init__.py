"""Figures and reports (downstream of every simulation layer).

day_figure: the SOC over a full day per block (the reference's Figure 6), :func:`~ebussim.report.day_figure.write_soc_figures`.
"""
