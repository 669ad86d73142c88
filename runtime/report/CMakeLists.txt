# report: `underact reproduce`'s runs, claims, figures (gnuplot) and report.md.
underact_layer(report
  SOURCES markdown_table.cc gnuplot.cc reproduction.cc claims.cc figures.cc report_markdown.cc
          sweep_figures.cc
  LAYERS sweep sim io)
