"""Figures and reports (downstream of every simulation layer).

day_figure: the SOC over a full day per block (the reference's Figure 6), :func:`~ebussim.report.day_figure.write_soc_figures`
(from a day's result: :func:`~ebussim.report.day_figure.write_day_figures`).
optimise_figures: the optimiser's Figures 10, 13, 14 and convergence, :func:`~ebussim.report.optimise_figures.write_optimise_figures`.
html: the HTML report of a run (:func:`~ebussim.report.html.write_run_report`) and of a comparison, from
the jinja2 templates in ``templates/``; run_figures its figures; charging_sites each charging site's power
over the day and each charger's occupancy; compare: :func:`~ebussim.report.compare.compare_runs`.
"""
