//! Writes the comparison with PDStrip for docs/validation.md: a Markdown table of discrepancy
//! measures on stdout and SVG figures into the folder given (default docs/figures).
//!
//! `cargo run --release -p searisk-cli --example pdstrip_validation -- docs/figures > /tmp/table.md`

use std::path::PathBuf;

use anyhow::Result;
use searisk_cli::io::write_atomic;
use searisk_cli::plot::{panels, Panel, Series};
#[path = "../tests/common/pdstrip.rs"]
mod pdstrip;

use pdstrip::{compare, Case, QUANTITIES};

fn main() -> Result<()> {
    let dir = PathBuf::from(
        std::env::args()
            .nth(1)
            .unwrap_or_else(|| "docs/figures".into()),
    );
    std::fs::create_dir_all(&dir)?;
    let text = std::fs::read_to_string("test-data/pdstrip/pdstrip_rao_subset.csv")?;
    let curves = compare(&text)?;
    println!("| hull | kn | heading | quantity | peak ratio | nRMS | ratio at ω = 0.2 |");
    println!("|---|---|---|---|---|---|---|");
    for ((case, q), c) in &curves {
        println!(
            "| {} | {} | {} | {} | {:.2} | {:.2} | {:.3} |",
            case.hull,
            case.speed_kn,
            case.heading_deg,
            q,
            c.peak_ratio(),
            c.nrms(),
            c.long_wave_ratio()
        );
    }
    let figures = [
        ("box", 0, 180),
        ("box", 5, 120),
        ("box", 40, 180),
        ("vhull", 5, 180),
        ("vhull", 5, 60),
        ("vhull", 40, 180),
        ("vhull", 40, 30),
    ];
    for (hull, kn, heading) in figures {
        let case = Case {
            hull: hull.into(),
            speed_kn: kn,
            heading_deg: heading,
        };
        let ps: Vec<Panel> = QUANTITIES
            .iter()
            // Roll in head and following seas is numerical noise in PDStrip (1e-5 rad/m).
            .filter(|(name, ..)| *name != "roll" || (heading != 0 && heading != 180))
            .filter_map(|(name, q, _, _)| {
                let c = curves.get(&(case.clone(), name.to_string()))?;
                let unit = if *name == "vbm_midship" {
                    "kN·m/m".to_string()
                } else {
                    q.rao_unit().to_string()
                };
                Some(Panel {
                    title: name.to_string(),
                    x_label: "wave frequency ω [rad/s]".into(),
                    y_label: unit,
                    series: vec![
                        Series {
                            label: "searisk".into(),
                            points: c
                                .omega
                                .iter()
                                .copied()
                                .zip(c.ours.iter().copied())
                                .collect(),
                        },
                        Series {
                            label: "PDStrip".into(),
                            points: c
                                .omega
                                .iter()
                                .copied()
                                .zip(c.reference.iter().copied())
                                .collect(),
                        },
                    ],
                })
            })
            .collect();
        let svg = panels(
            &format!("{hull}, {kn} kn, heading {heading}°: searisk closed form vs PDStrip"),
            &ps,
            3,
        )?;
        write_atomic(
            &dir.join(format!("pdstrip_{hull}_{kn}kn_{heading}.svg")),
            svg.as_bytes(),
        )?;
    }
    // Roll: the closed form with potential damping only (μ = 0), as PDStrip.
    let roll_cases = [
        ("box", 0, 90),
        ("box", 0, 60),
        ("box", 5, 90),
        ("vhull", 5, 90),
        ("vhull", 5, 60),
        ("vhull", 5, 30),
    ];
    let ps: Vec<Panel> = roll_cases
        .iter()
        .filter_map(|&(hull, kn, heading)| {
            let case = Case {
                hull: hull.into(),
                speed_kn: kn,
                heading_deg: heading,
            };
            let c = curves.get(&(case, "roll".to_string()))?;
            let pts = |v: &[f64]| c.omega.iter().copied().zip(v.iter().copied()).collect();
            Some(Panel {
                title: format!("roll, {hull} {kn} kn {heading}°"),
                x_label: "wave frequency ω [rad/s]".into(),
                y_label: "rad/m".into(),
                series: vec![
                    Series {
                        label: "searisk (μ = 0)".into(),
                        points: pts(&c.ours),
                    },
                    Series {
                        label: "PDStrip".into(),
                        points: pts(&c.reference),
                    },
                ],
            })
        })
        .collect();
    let svg = panels(
        "Roll: searisk closed form (potential damping only) vs PDStrip",
        &ps,
        3,
    )?;
    write_atomic(&dir.join("pdstrip_roll.svg"), svg.as_bytes())?;
    Ok(())
}
