// One table of the parameters a user sets: for each field of InteractionSpec and Material its name (the JSON
// key; the CLI flag is the name with dashes), member, unit, allowed range, help and calibration grid. It drives
// validation, the JSON reader and writer (repose/config.cpp), the CLI flags (cli/common.cpp), calibration's
// lookup (soils/) and `soildem laws --json`; which laws read a field comes from the laws' own `info`.
#pragma once

#include "law_info.hpp"
#include "material.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace soildem {

/// An interval; NaN is never inside. `upper` and `lower` name a field of the same struct whose value (times
/// `lower_factor`) is the bound.
struct Range {
    double lo = 0, hi = kInfinity;
    bool lo_open = false, hi_open = true;
    const char* text = nullptr;   ///< shown instead of the numbers, e.g. "[0, pi/2)"
    const char* upper = nullptr;  ///< e.g. "friction_static": the bound is that field's value
    const char* lower = nullptr;  ///< e.g. "cylinder_diameter"
    double lower_factor = 1;
};

template <class T>
struct Field {
    const char* name;               ///< JSON key; the CLI flag is --name with '_' -> '-'
    double T::*number = nullptr;    ///< a number field, or
    bool T::*flag = nullptr;        ///< a yes/no field (JSON true/false, a CLI flag without value)
    const char* unit = "";          ///< SI unit, "" if dimensionless
    Range range{};
    const char* note = "";          ///< what special values mean, e.g. "(0 = from E*L)"
    const char* help = "";
    bool omit_when_default = false; ///< JSON writer: written only when not the default, so the stored parameters
                                    ///< of runs made before the field existed stay the same (`--resume`)
    std::vector<double> grid{};     ///< calibration grid of a law's strength field (LawInfo::strength)
    const char* alias = nullptr;    ///< an older CLI flag name kept working ("friction")
};

const std::vector<Field<InteractionSpec>>& interaction_fields();
const std::vector<Field<Material>>& material_fields();

/// The row of `name`, or nullptr.
const Field<InteractionSpec>* find_interaction_field(const std::string& name);

/// "(0, 1]", "[0, friction_static]", "[0, inf) N/m (0 = from E*L)": the range as messages and help show it.
template <class T>
std::string allowed_text(const Field<T>& f) {
    std::string text;
    if (f.flag) text = "true or false";
    else if (f.range.text) text = f.range.text;
    else {
        const auto bound = [](double v) { return std::isinf(v) ? std::string(v > 0 ? "inf" : "-inf") : format_value(v); };
        text = std::string(f.range.lo_open ? "(" : "[") + (f.range.lower ? std::string(f.range.lower) : bound(f.range.lo)) +
               ", " + (f.range.upper ? std::string(f.range.upper) : bound(f.range.hi)) + (f.range.hi_open ? ")" : "]");
    }
    if (*f.unit) text += std::string(" ") + f.unit;
    if (*f.note) text += std::string(" ") + f.note;
    return text;
}

/// The fields a law reads: LawInfo::parameters split at spaces.
std::vector<std::string> parameter_names(const LawInfo& law);
/// Whether `law` reads `field`.
bool reads(const LawInfo& law, const std::string& field);

/// Labels ("cohesion JKR", "added cohesion") of the laws that read an InteractionSpec field.
std::vector<std::string> laws_reading(const std::string& field);

/// "work_of_adhesion = 9.5 J/m^2, ...": the values of the fields a law reads (LawInfo::parameters).
std::string parameter_summary(const LawInfo& law, const InteractionSpec&);

/// Throws InvalidParameter "who.name = value is outside the allowed range ..." for the first number field of
/// `value` outside its range (any struct with a table of Field rows). The field is named as the user wrote
/// it: "who.name" in a configuration file; with who = "" a command-line flag's "name" (and "name2" for the
/// second body of `collide`, suffix "2").
template <class T>
void validate_fields(const T& value, const std::vector<Field<T>>& fields, const std::string& who,
                     const std::string& suffix = "", const T* their_defaults = nullptr) {
    static const T struct_defaults{};
    const T& defaults = their_defaults ? *their_defaults : struct_defaults;  // what the user started from
    const auto row = [&](const char* name) -> const Field<T>& {
        for (const auto& g : fields)
            if (std::string(g.name) == name) return g;
        throw std::logic_error(std::string("no field ") + name);
    };
    const auto field_value = [&](const char* name) { return value.*(row(name).number); };
    for (const auto& f : fields) {
        if (!f.number) continue;
        const double v = value.*(f.number);
        const double lo = f.range.lower ? f.range.lower_factor * field_value(f.range.lower) : f.range.lo;
        const double hi = f.range.upper ? field_value(f.range.upper) + 1e-15 : f.range.hi;  // mu_d = mu_s allowed
        const bool above_lo = f.range.lo_open ? v > lo : v >= lo;
        const bool below_hi = f.range.hi_open ? v < hi : v <= hi;
        if (above_lo && below_hi) continue;
        // a bound set by another field: if that one is not at its default and this one is, the user wrote that
        // one, so it leads ("geometry.cylinder_diameter = 1.5 m must be below geometry.base_diameter = 0.13 m")
        const char* other = !above_lo ? f.range.lower : !below_hi ? f.range.upper : nullptr;
        if (other && v == defaults.*(f.number) && field_value(other) != defaults.*(row(other).number)) {
            const Field<T>& o = row(other);
            const auto shown = [&](const Field<T>& g, double x) {
                return field_label(who, g.name) + suffix + " = " + format_value(x) + (*g.unit ? std::string(" ") + g.unit : "");
            };
            throw InvalidParameter(shown(o, field_value(other)) + (!above_lo ? " must be below " : " must be at least ") +
                                   shown(f, v) + (f.range.lower_factor != 1 && !above_lo
                                                      ? " / " + format_value(f.range.lower_factor) : std::string()));
        }
        require(false, field_label(who, f.name) + suffix, v, allowed_text(f));
    }
}

/// `defaults`: the values the user's file starts from (the configuration's, not the struct's), so a refusal
/// that involves two fields leads with the one the user changed.
void validate(const InteractionSpec&, const std::string& who, const InteractionSpec* defaults = nullptr);
void validate(const Material&, const std::string& who, const std::string& suffix = "");

/// The liquid of one bridge must be less than the smaller particle's volume (radius r_min [m]).
void validate_bridge_volume(const InteractionSpec&, double r_min, const std::string& who);

}  // namespace soildem
