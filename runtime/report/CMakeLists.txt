# report: `underact reproduce`'s runs, claims, figures (gnuplot) and report.md; a run's
# animation (motion.gif).
underact_layer(report
  SOURCES markdown_table.cc gnuplot.cc reproduction.cc claims.cc figures.cc report_markdown.cc
          sweep_figures.cc score_figures.cc identification_figure.cc animation.cc
  LAYERS sweep sim model io)
set_source_files_properties(reproduction.cc PROPERTIES
  COMPILE_DEFINITIONS UNDERACT_SENSITIVITY_SWEEP="${PROJECT_SOURCE_DIR}/sweeps/sensitivity.yaml")
