//! `vortex-barge rao`: response amplitude operators of the freely floating
//! barge in regular beam waves (DBG88 figures 8-11), as CSV on stdout and a
//! PNG plot.
//!
//! With `--vortex off` this is the linear frequency-domain solution of
//! DBG88 eq. (32), `[-w^2 (M + A) - i w B + C] X = f`, per unit wave
//! amplitude, from exactly the coefficients the FMU uses (the same
//! [`Barge`] object and its interpolated table), about the centre of gravity.
//! Columns: `omega,period,sway_rao,heave_rao,roll_rao` (m/m, m/m, rad/m),
//! then the phases of each (rad, time factor `e^{-iwt}`, relative to the wave
//! crest at the centreline).
//!
//! With `--vortex on` the response is the solution of DBG88 eq. (45) with
//! the first-harmonic bilge-vortex forces for the wave amplitude
//! `--wave-amplitude` ([`crate::response::ResponseModel::solve_free`], one
//! section solve per frequency with
//! `--edge-panels` hull panels (default
//! [`crate::response::response_panels`]), about `G`, the frequencies
//! shared between the cores by
//! [`crate::response::ResponseModel::frequencies`]), with the Morison
//! coefficients of the bilge's stored 1000-cycle edge-solver table
//! ([`crate::edge_vortex::bilge`], [`vortex_rao_sweep`]); the
//! RAO is the amplitude per unit wave amplitude. Extra columns:
//! `iterations,residual` (Newton, relative residual) and the potential-flow
//! roll RAO of the same solve `roll_rao_linear`. Default range:
//! `w^2 B/(2g)` from 0.05 to 3 (the `hydro` command's). `--panels` and
//! `--n-frequencies` configure the coefficient table of `--vortex off` only.

use std::path::PathBuf;

use super::plot::{line_chart, Series, BLUE, GREEN, ORANGE};
use super::{finite, positive, CliError, CliResult};
use crate::barge::{Barge, Parameters};
use crate::response::{
    response_panels, BargeSpec, FreeResponse, FrequencyData, ResponseError, ResponseModel,
};
use crate::vortex_force::MorisonInput;

/// Vortex damping in the response.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum OnOff {
    /// With the bilge-vortex forces (DBG88 eqs. 44-45).
    On,
    /// Potential flow only (linear RAO).
    Off,
}

/// The barge and fluid parameters shared by the response commands.
#[derive(Debug, Clone, clap::Args)]
pub struct BargeArgs {
    /// Beam B (m).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub beam: f64,
    /// Draught T (m).
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    pub draft: f64,
    /// Length L (m).
    #[arg(long, default_value_t = 3.25, allow_negative_numbers = true)]
    pub length: f64,
    /// Height of G above the keel (m).
    #[arg(long, default_value_t = 0.3, allow_negative_numbers = true)]
    pub kg: f64,
    /// Roll radius of gyration about G (m).
    #[arg(long, default_value_t = 0.4, allow_negative_numbers = true)]
    pub roll_gyradius: f64,
    /// Water density (kg/m^3).
    #[arg(long, default_value_t = 1025.0, allow_negative_numbers = true)]
    pub rho: f64,
    /// Gravitational acceleration (m/s^2).
    #[arg(long, default_value_t = 9.81, allow_negative_numbers = true)]
    pub g: f64,
    /// Panels on the whole section.
    #[arg(long)]
    pub panels: Option<i32>,
    /// Frequencies of the coefficient table.
    #[arg(long)]
    pub n_frequencies: Option<i32>,
}

impl BargeArgs {
    /// The FMU parameters these arguments describe (others at their defaults).
    pub fn parameters(&self) -> Result<Parameters, CliError> {
        let mut p = Parameters::default();
        p.beam = positive("beam", self.beam)?;
        p.draft = positive("draft", self.draft)?;
        p.length = positive("length", self.length)?;
        p.kg = finite("kg", self.kg)?;
        p.roll_gyradius = positive("roll-gyradius", self.roll_gyradius)?;
        p.rho = positive("rho", self.rho)?;
        p.g = positive("g", self.g)?;
        if let Some(n) = self.panels {
            p.n_panels = n;
        }
        if let Some(n) = self.n_frequencies {
            p.n_frequencies = n;
        }
        p.validate().map_err(|e| CliError::new(e.to_string()))?;
        Ok(p)
    }
}

/// Arguments of `vortex-barge rao`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub barge: BargeArgs,
    /// Wave amplitude H (m); matters only with vortex forces.
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    pub wave_amplitude: f64,
    /// Vortex forces on or off.
    #[arg(long, value_enum, default_value = "off")]
    pub vortex: OnOff,
    /// Explicit comma-separated frequencies (rad/s); overrides the range.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub omega: Vec<f64>,
    /// Lowest frequency (rad/s); default: the coefficient table's lowest.
    #[arg(long, allow_negative_numbers = true)]
    pub omega_min: Option<f64>,
    /// Highest frequency (rad/s); default: the coefficient table's highest.
    #[arg(long, allow_negative_numbers = true)]
    pub omega_max: Option<f64>,
    /// Number of frequencies of the range.
    #[arg(long, default_value_t = 60)]
    pub n_omega: usize,
    /// Where to write the plot (PNG); `none` for no plot.
    #[arg(long, default_value = "target/plots/rao.png")]
    pub plot: PathBuf,
    /// Hull panels of the section solves with `--vortex on` (default: the
    /// smallest count that resolves the bilge window, 160 for the default
    /// barge).
    #[arg(long)]
    pub edge_panels: Option<usize>,
}

/// Run the subcommand.
pub fn run(args: &Args) -> CliResult {
    let p = args.barge.parameters()?;
    if !(args.wave_amplitude.is_finite() && args.wave_amplitude >= 0.0) {
        return Err(CliError::new(format!(
            "--wave-amplitude must be finite and >= 0, got {}",
            args.wave_amplitude
        )));
    }
    if args.vortex == OnOff::On {
        return run_vortex(args);
    }
    let barge = Barge::new(&p).map_err(|e| CliError::new(format!("model: {e}")))?;
    let table = &barge.coefficients().omega;
    let (tmin, tmax) = (table[0], table[table.len() - 1]);
    let omegas: Vec<f64> = if !args.omega.is_empty() {
        args.omega.clone()
    } else {
        let lo = args.omega_min.unwrap_or(tmin);
        let hi = args.omega_max.unwrap_or(tmax);
        if args.n_omega == 0
            || !(lo.is_finite() && hi.is_finite())
            || hi < lo
            || (args.n_omega > 1 && hi == lo)
        {
            return Err(CliError::new(format!(
                "empty or invalid frequency range: --omega-min {lo} --omega-max {hi} --n-omega {}",
                args.n_omega
            )));
        }
        let n = args.n_omega;
        (0..n)
            .map(|k| {
                if n == 1 {
                    lo
                } else {
                    lo + (hi - lo) * k as f64 / (n - 1) as f64
                }
            })
            .collect()
    };
    for &w in &omegas {
        if !(w.is_finite() && w >= tmin && w <= tmax) {
            return Err(CliError::new(format!(
                "frequency {w} rad/s is outside the coefficient table [{tmin:.6}, {tmax:.6}] rad/s"
            )));
        }
    }
    println!("omega,period,sway_rao,heave_rao,roll_rao,sway_phase,heave_phase,roll_phase");
    let mut curves: [Vec<(f64, f64)>; 3] = Default::default();
    for &w in &omegas {
        let x = barge
            .rao(w)
            .map_err(|e| CliError::new(format!("model: {e}")))?;
        println!(
            "{w},{},{},{},{},{},{},{}",
            2.0 * std::f64::consts::PI / w,
            x[0].norm(),
            x[1].norm(),
            x[2].norm(),
            x[0].arg(),
            x[1].arg(),
            x[2].arg()
        );
        for j in 0..3 {
            curves[j].push((w, x[j].norm()));
        }
    }
    if args.plot.as_os_str() != "none" {
        line_chart(
            &args.plot,
            "Linear RAOs in beam waves (potential flow)",
            "wave frequency (rad/s)",
            "RAO (m/m, rad/m)",
            &rao_series(&curves),
        )?;
        eprintln!("plot written to {}", args.plot.display());
    }
    Ok(())
}

/// The frequency of a response command and its hydrodynamic data: `omega`
/// if given (checked positive), otherwise the natural roll frequency about
/// the centreline point at height `y_ref` (a `y` coordinate).
pub fn roll_frequency_data(
    model: &ResponseModel,
    omega: Option<f64>,
    y_ref: f64,
) -> Result<(f64, FrequencyData), CliError> {
    let w = match omega {
        Some(w) => positive("omega", w)?,
        None => model
            .natural_roll_frequency(y_ref)
            .map_err(|e| CliError::new(e.to_string()))?,
    };
    let d = model
        .frequency(w)
        .map_err(|e| CliError::new(e.to_string()))?;
    Ok((w, d))
}

/// The sway, heave and roll RAO curves of a plot.
fn rao_series(curves: &[Vec<(f64, f64)>]) -> Vec<Series<'_>> {
    let names = ["sway (m/m)", "heave (m/m)", "roll (rad/m)"];
    let colors = [BLUE, GREEN, ORANGE];
    (0..3)
        .map(|j| Series {
            label: names[j],
            points: &curves[j],
            color: colors[j],
            dashed: false,
        })
        .collect()
}

impl BargeArgs {
    /// The barge of these arguments for the response solver, with `panels`
    /// hull panels.
    pub fn response_spec(&self, panels: usize) -> Result<BargeSpec, CliError> {
        Ok(self.parameters()?.response_spec(panels))
    }

    /// The barge of these arguments for the response solver, with the
    /// hull panels of [`response_panels`].
    pub fn response_spec_default(&self) -> Result<BargeSpec, CliError> {
        let mut spec = self.response_spec(0)?;
        spec.panels = response_panels(&spec).map_err(|e| CliError::new(e.to_string()))?;
        Ok(spec)
    }

    /// The frequency-domain response model of these arguments (section
    /// solve with the panels of [`response_panels`], the Morison
    /// coefficients of the edge solver for the right-angled bilge).
    pub fn response_model(&self) -> Result<ResponseModel, CliError> {
        let spec = self.response_spec_default()?;
        ResponseModel::new(spec, edge_solver_morison()).map_err(|e| CliError::new(e.to_string()))
    }
}

/// `Ā`, `B̄` of the edge solver for the right-angled bilge (the stored
/// 1000-cycle table, [`crate::edge_vortex::bilge`]).
fn edge_solver_morison() -> MorisonInput {
    MorisonInput::from_coefficients(&crate::edge_vortex::bilge_coefficients())
}

/// The computation of `rao --vortex on`: the free response with vortex
/// forces in waves of amplitude `a` at each of `omegas`, for the barge
/// `spec`: the section solves ([`ResponseModel::frequencies`], shared
/// between the cores), then the Newton solves of eq. (45), with the bilge's
/// stored `Ā`, `B̄`.
pub fn vortex_rao_sweep(
    spec: BargeSpec,
    omegas: &[f64],
    a: f64,
) -> Result<(ResponseModel, Vec<FreeResponse>), CliError> {
    let err = |e: ResponseError| CliError::new(e.to_string());
    let model = ResponseModel::new(spec, edge_solver_morison()).map_err(err)?;
    let data = model.frequencies(omegas).map_err(err)?;
    let responses = data
        .iter()
        .map(|d| {
            model
                .solve_free(d, a, true)
                .map_err(|e| CliError::new(format!("omega {}: {e}", d.omega)))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok((model, responses))
}

/// Frequencies of `--omega` or the range (defaults `lo`, `hi`).
fn frequencies(args: &Args, lo: f64, hi: f64) -> Result<Vec<f64>, CliError> {
    if !args.omega.is_empty() {
        for &w in &args.omega {
            positive("omega", w)?;
        }
        return Ok(args.omega.clone());
    }
    let lo = args.omega_min.unwrap_or(lo);
    let hi = args.omega_max.unwrap_or(hi);
    if args.n_omega == 0
        || !(lo.is_finite() && hi.is_finite() && lo > 0.0)
        || hi < lo
        || (args.n_omega > 1 && hi == lo)
    {
        return Err(CliError::new(format!(
            "empty or invalid frequency range: --omega-min {lo} --omega-max {hi} --n-omega {}",
            args.n_omega
        )));
    }
    let n = args.n_omega;
    Ok((0..n)
        .map(|k| {
            if n == 1 {
                lo
            } else {
                lo + (hi - lo) * k as f64 / (n - 1) as f64
            }
        })
        .collect())
}

fn run_vortex(args: &Args) -> CliResult {
    if args.wave_amplitude <= 0.0 {
        return Err(CliError::new(
            "--wave-amplitude must be positive with --vortex on",
        ));
    }
    let spec = match args.edge_panels {
        Some(n) => args.barge.response_spec(n)?,
        None => args.barge.response_spec_default()?,
    };
    let omegas = frequencies(
        args,
        (2.0 * spec.g * 0.05 / spec.beam).sqrt(),
        (2.0 * spec.g * 3.0 / spec.beam).sqrt(),
    )?;
    let a = args.wave_amplitude;
    let (_, responses) = vortex_rao_sweep(spec, &omegas, a)?;
    println!("omega,period,sway_rao,heave_rao,roll_rao,sway_phase,heave_phase,roll_phase,iterations,residual,roll_rao_linear");
    let mut curves: [Vec<(f64, f64)>; 4] = Default::default();
    for r in &responses {
        let w = r.omega;
        let x = r.motion;
        println!(
            "{w},{},{},{},{},{},{},{},{},{:e},{}",
            2.0 * std::f64::consts::PI / w,
            x[0].norm() / a,
            x[1].norm() / a,
            x[2].norm() / a,
            x[0].arg(),
            x[1].arg(),
            x[2].arg(),
            r.iterations,
            r.residual,
            r.linear[2].norm() / a
        );
        for j in 0..3 {
            curves[j].push((w, x[j].norm() / a));
        }
        curves[3].push((w, r.linear[2].norm() / a));
    }
    if args.plot.as_os_str() != "none" {
        let title = format!("RAOs with bilge-vortex forces, wave amplitude {a} m");
        line_chart(
            &args.plot,
            &title,
            "wave frequency (rad/s)",
            "RAO (m/m, rad/m)",
            &{
                let mut series = rao_series(&curves);
                series.push(Series {
                    label: "roll, potential flow (rad/m)",
                    points: &curves[3],
                    color: ORANGE,
                    dashed: true,
                });
                series
            },
        )?;
        eprintln!("plot written to {}", args.plot.display());
    }
    Ok(())
}
