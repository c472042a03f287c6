# io: what a run writes. CSV tables (read and written), JSON, spectra (accelerance), the
# results folder and its plots (plot_results.py, run with the Python that has matplotlib).
target_sources(graindamp_core PRIVATE
  csv_table.cc
  decimating_filter.cc
  ensemble_average.cc
  json_writer.cc
  results_writer.cc
  vtu_writer.cc
  vtk_files.cc
  vtk_series.cc
  spectra.cc
  spectral_metrics.cc
  run_peaks.cc
  frequency_response_file.cc)
