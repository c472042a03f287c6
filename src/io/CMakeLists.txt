# io: what a run writes. Spectra (accelerance), the results folder and its plots
# (plot_results.py, run with the Python that has matplotlib), the ParaView files.
target_sources(graindamp_io PRIVATE
  decimating_filter.cc
  ensemble_average.cc
  record_rows.cc
  vtu_writer.cc
  vtk_files.cc
  vtk_series.cc
  spectra.cc
  spectral_metrics.cc
  run_peaks.cc
  frequency_response_file.cc)
