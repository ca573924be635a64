#pragma once
// What `gyrorig campaign` writes: campaign.json (the file as read and every trial's fits) and
// certificate.json (the device, the procedure and conditions, the reference and its
// traceability, the results with expanded uncertainties, and the figures against the truth).
// docs/campaigns.md describes both.
#include <nlohmann/json.hpp>
#include <vector>

#include "gyrorig/campaign/combine.hpp"

namespace gyrorig::app {

inline constexpr const char* kCampaignFormat = "gyrorig-campaign/1";
inline constexpr const char* kCertificateFormat = "gyrorig-certificate/1";

nlohmann::json campaign_json(const campaign::CampaignSpec& spec,
                             const std::vector<campaign::TrialOutcome>& outcomes);

// `figures`: the PNG files' names, listed in the certificate.
nlohmann::json certificate_json(const campaign::CampaignSpec& spec,
                                const campaign::CampaignFigures& figures,
                                const std::vector<std::string>& figure_files);

// A figure beside its as-built value: the error and whether the interval value +- expanded
// holds the truth.
nlohmann::json holds_json(double value, double truth, double expanded);

// certificate.json's results.misalignment and results.g_sensitivity (the T rows, the angles
// with U at k = 2, the g-sensitivity's at Student's t for its dof, or why they were not
// determined), and the same
// against the as-built values.
nlohmann::json misalignment_results_json(const campaign::MisalignmentFigures& m);
nlohmann::json misalignment_truth_json(const campaign::MisalignmentFigures& m);

// A weighted mean as the certificate gives it: value, standard error (and its two sources),
// expanded uncertainty and its coverage factor (combine.hpp), the number of estimates.
nlohmann::json combined_json(const campaign::Combined& c);

}  // namespace gyrorig::app
