"""Tables of the depth-averaged theory, §4–5: Figures 2–5 and the quadrature convergence study.

One function per table rule, named like the rule: ``rule(settings, material, inputs)`` returns
the rule's tables keyed like its named outputs.
"""

from chuteflow.pipeline import cross_section_cases
from chuteflow.studies import sweeps


def fig02_profiles(settings, material, inputs):
    return {
        "profiles": sweeps.profiles_by_aspect_ratio(
            settings["eps"], settings["slope_deg"], settings["y_points"], material
        )
    }


def fig03_profiles(settings, material, inputs):
    return {
        "profiles": sweeps.profiles_by_wall_friction(
            settings["eps"], settings["slope_deg"], settings["zeta_w_deg"], settings["y_points"], material
        ),
        "slip_velocity": sweeps.slip_velocity_curve(
            settings["eps"],
            settings["slope_deg"],
            settings["inset_zeta_w_max_deg"],
            settings["inset_points"],
            material,
        ),
    }


def fig04a_critical_wall_friction(settings, material, inputs):
    eps = sweeps.log_spaced(settings["eps_min"], settings["eps_max"], settings["points"])
    return {"critical": sweeps.critical_wall_friction_table(eps, [settings["slope_deg"]], material)}


def fig04b_critical_wall_friction(settings, material, inputs):
    slopes = sweeps.evenly_spaced(settings["slope_min_deg"], settings["slope_max_deg"], settings["points"])
    return {"critical": sweeps.critical_wall_friction_table([settings["eps"]], slopes, material)}


def fig05_cross_sections(settings, material, inputs):
    return sweeps.reconstructed_cross_sections(
        cross_section_cases(settings),
        settings["slope_deg"],
        settings["y_points"],
        settings["z_points"],
        settings["profile_y_hat"],
        material,
    )


def depth_averaged_convergence(settings, material, inputs):
    return {
        "convergence": sweeps.depth_averaged_convergence(
            cross_section_cases(settings), settings["slope_deg"], settings["panels"], material
        )
    }
