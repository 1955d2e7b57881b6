# ifom_report_core: the run report computed only from recorded data (time series
# reader, per-vehicle indices, Markdown/JSON writers, gnuplot pictures). No DDS.
add_library(ifom_report_core STATIC
  src/campaign.cpp
  src/compare.cpp
  src/faults.cpp
  src/formation.cpp
  src/metrics.cpp
  src/operation.cpp
  src/plots.cpp
  src/report.cpp
  src/ride.cpp
  src/run_report.cpp
  src/service.cpp
  src/time_series.cpp)
target_include_directories(ifom_report_core PUBLIC include)
# Eigen: the FFT of the ride comfort weighting (unsupported/Eigen/FFT, kissfft).
target_link_libraries(ifom_report_core PUBLIC ifom_core ifom_json PRIVATE ifom_csv ifom_cli Eigen3::Eigen ifom_warnings)

add_executable(ifom_report main.cpp)
target_link_libraries(ifom_report PRIVATE ifom_report_core ifom_cli ifom_warnings)

# ifom_campaign: the table and picture of a V2V channel campaign (v2v_campaign.sh).
add_executable(ifom_campaign campaign_main.cpp)
target_link_libraries(ifom_campaign PRIVATE ifom_report_core ifom_cli ifom_warnings)
