#include <meso_support/displace/inverse_displacement_table.h>

#include <fmt/format.h>

#include <algorithm>

namespace meso {

std::string DisplaceVariant::label() const {
    const std::string name = displaceTechniqueName(technique);
    return maxSteps > 0 ? fmt::format("{}@{}", name, maxSteps) : name;
}

const std::vector<int>& defaultStepBudgets() {
    static const std::vector<int> budgets{2, 4, 8, 16, 32, 64, 128};
    return budgets;
}

bool isLinearSearch(DisplaceTechnique technique) {
    return technique == DisplaceTechnique::kSteep || technique == DisplaceTechnique::kPom ||
           technique == DisplaceTechnique::kRelief;
}

std::vector<DisplaceVariant> displaceVariants(const std::vector<DisplaceTechnique>& techniques,
                                              const std::vector<int>& budgets, int shellSteps) {
    std::vector<DisplaceVariant> variants;
    for (DisplaceTechnique t : techniques) {
        if (isLinearSearch(t))
            for (int steps : budgets) variants.push_back({t, steps});
        else if (t == DisplaceTechnique::kShell)
            variants.push_back({t, shellSteps});
        else
            variants.push_back({t, 0});
    }
    return variants;
}

std::string budgetReachedLine(DisplaceTechnique technique, const std::vector<BudgetError>& errors,
                              double thresholdTexels) {
    const char* name = displaceTechniqueName(technique);
    for (size_t i = 0; i < errors.size(); ++i) {
        if (errors[i].meanTexelError >= thresholdTexels) continue;
        std::string line = fmt::format("- `{}` reaches a mean error under {} texel at {} max steps",
                                       name, thresholdTexels, errors[i].maxSteps);
        if (i == 0) return line + ", the smallest budget measured.\n";
        return line + fmt::format(" ({}: {:.3f} texel).\n", errors[i - 1].maxSteps,
                                  errors[i - 1].meanTexelError);
    }
    return fmt::format("- `{}` stays above {} texel up to {} max steps.\n", name, thresholdTexels,
                       errors.empty() ? 0 : errors.back().maxSteps);
}

std::string maxMipGoalLine(double maxMipTexelError, double maxMipFetches, double pom64Fetches) {
    const double ratio = maxMipFetches / pom64Fetches;
    const bool met = maxMipTexelError < 0.5 && ratio <= 1.0 / 3.0;
    return fmt::format("- `maxmip`: mean error {:.3f} texel with {:.1f} fetches per pixel, {:.2f} "
                       "of `pom@64`'s {:.1f} (goal: under 0.5 texel with at most a third of the "
                       "fetches: {}).\n",
                       maxMipTexelError, maxMipFetches, ratio, pom64Fetches,
                       met ? "met" : "not met");
}

Image imageGrid(const std::vector<std::vector<Image>>& cells, int cellWidth, int cellHeight) {
    size_t columns = 0;
    for (const auto& row : cells) columns = std::max(columns, row.size());
    Image grid(int(columns) * cellWidth, int(cells.size()) * cellHeight, 3);
    for (size_t r = 0; r < cells.size(); ++r) {
        for (size_t c = 0; c < cells[r].size(); ++c) {
            const Image& cell = cells[r][c];
            if (cell.empty()) continue;
            for (int y = 0; y < std::min(cellHeight, cell.height()); ++y) {
                for (int x = 0; x < std::min(cellWidth, cell.width()); ++x) {
                    for (int k = 0; k < 3; ++k) {
                        const float v = cell.at(x, y, std::min(k, cell.channels() - 1));
                        grid.at(int(c) * cellWidth + x, int(r) * cellHeight + y, k) =
                            v > 2.0f ? 0.0f : v;
                    }
                }
            }
        }
    }
    return grid;
}

} // namespace meso
