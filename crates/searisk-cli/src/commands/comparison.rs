//! The parts of `searisk compare` beyond significant values: measured transfer functions
//! against the closed form, and event rates from relative-motion records against (7.2)/(7.3).

use anyhow::Result;
use searisk::seakeeping::{Quantity, ResponseId, ResponseModel};
use searisk::signal::crossing::upcrossings;
use searisk::signal::transfer::{absolute_frequencies, h1};
use searisk::signal::{WelchOptions, Window};
use searisk::statistics::events::{green_water, slamming};
use searisk::statistics::ShortTerm;
use searisk::Ship;

use crate::io::records::Record;
use crate::io::{header, Table};
use crate::plot::{Panel, Series};
use searisk::signal::fit::Condition;

/// The measured channels of a record: the wave channel's name and each response channel
/// (name, response, unit), with the Welch segment length.
pub struct RecordChannels<'a> {
    /// The record.
    pub record: &'a Record,
    /// Name of the wave channel.
    pub wave: &'a str,
    /// Response channels: name, response, SI unit.
    pub channels: &'a [(String, ResponseId, &'static str)],
    /// Welch segment length [samples].
    pub nperseg: usize,
}

/// Measured H1 (response per wave channel) against the predicted |Φ| at the wave frequency of
/// each encounter-frequency bin, where that frequency is unique (head and beam seas; following
/// seas bins with several wave frequencies are skipped). Long-crested prediction at heading β.
pub fn rao_comparison(
    ship: &Ship,
    recorded: &RecordChannels<'_>,
    condition: &Condition<'_>,
    extra: &[String],
) -> Result<(Table, Vec<Panel>)> {
    let RecordChannels {
        record,
        wave,
        channels,
        nperseg,
    } = *recorded;
    let (speed, beta) = (condition.speed, condition.heading);
    let x = &record.channel(wave)?.values;
    let model = ResponseModel::new(ship);
    let opt = WelchOptions::new(Window::Hann, nperseg);
    let mut lines = extra.to_vec();
    lines.push(format!(
        "measured: H1 against `{wave}` with coherence; predicted: closed-form |RAO| at the wave frequency of each \
         encounter frequency (long-crested), bins with several wave frequencies skipped"
    ));
    let mut t = Table::new(
        header(&lines),
        &[
            "channel",
            "frequency_hz",
            "omega_rad_s",
            "measured_amplitude",
            "predicted_amplitude",
            "coherence",
            "unit",
        ],
    );
    let mut panels = Vec::new();
    for (name, r, unit) in channels {
        let y = &record.channel(name)?.values;
        let pos = r.position(ship);
        let (mut meas, mut pred) = (Vec::new(), Vec::new());
        for p in h1(x, y, record.fs, &opt)? {
            let we = 2.0 * std::f64::consts::PI * p.frequency;
            let roots = absolute_frequencies(we, speed, beta.cos(), ship.g());
            let w = match roots[..] {
                [w] if p.frequency > 0.0 => w,
                _ => continue,
            };
            let phi = model
                .evaluate(w, speed, beta)
                .value(r.quantity, &pos)
                .norm();
            t.rows.push(vec![
                name.clone().into(),
                p.frequency.into(),
                w.into(),
                p.h.norm().into(),
                phi.into(),
                p.coherence.into(),
                format!("{unit}/m").into(),
            ]);
            // Plot up to 1 Hz of encounter frequency, where ship motions live.
            if p.frequency <= 1.0 {
                if p.coherence > 0.5 {
                    meas.push((p.frequency, p.h.norm()));
                }
                pred.push((p.frequency, phi));
            }
        }
        panels.push(Panel {
            title: format!("{name} per wave"),
            x_label: "encounter frequency [Hz]".into(),
            y_label: format!("[{unit}/m]"),
            series: vec![
                Series {
                    label: "searisk".into(),
                    points: pred,
                },
                Series {
                    label: "measured H1 (coherence > 0.5)".into(),
                    points: meas,
                },
            ],
        });
    }
    Ok((t, panels))
}

/// Event rates of `relative_motion_<POINT>` channels: deck wetness (water above the local
/// freeboard, −r > f_b) and keel emergence (r > d), counted as up-crossings, against the
/// predicted rates of (7.3) and of (7.2) without the velocity condition (V_cr = 0), from the
/// relative-motion moments in the given sea.
pub fn event_comparison(
    ship: &Ship,
    record: &Record,
    condition: &Condition<'_>,
    extra: &[String],
) -> Result<Option<Table>> {
    let Condition {
        sea,
        grid,
        speed,
        heading: beta,
    } = *condition;
    let mut lines = extra.to_vec();
    lines.push(
        "deck_wetness: up-crossings of the freeboard by -relative motion (7.3); keel_emergence: up-crossings of the \
         local draught by relative motion ((7.2) with V_cr = 0)"
            .into(),
    );
    let mut t = Table::new(
        header(&lines),
        &[
            "channel",
            "event",
            "level_m",
            "measured_per_hour",
            "predicted_per_hour",
        ],
    );
    let hours = record.channels[0].values.len() as f64 / record.fs / 3600.0;
    for (i, p) in ship.point_ids().zip(ship.points()) {
        let Ok(c) = record.channel(&format!("relative_motion_{}", p.name)) else {
            continue;
        };
        let st = ShortTerm::new(
            ship,
            sea,
            grid.clone(),
            vec![ResponseId {
                quantity: Quantity::RelativeMotion,
                point: Some(i),
            }],
        )?;
        let m = st.moments(speed, beta)[0];
        if let Some(f) = p.freeboard {
            let neg: Vec<f64> = c.values.iter().map(|v| -v).collect();
            t.rows.push(vec![
                c.name.clone().into(),
                "deck_wetness".into(),
                f.into(),
                (upcrossings(&neg, f) as f64 / hours).into(),
                green_water(&m, f).rate_per_hour.into(),
            ]);
        }
        if let Some(d) = p.local_draught {
            t.rows.push(vec![
                c.name.clone().into(),
                "keel_emergence".into(),
                d.into(),
                (upcrossings(&c.values, d) as f64 / hours).into(),
                slamming(&m, d, 0.0).rate_per_hour.into(),
            ]);
        }
    }
    Ok((!t.rows.is_empty()).then_some(t))
}
