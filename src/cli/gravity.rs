//! `lvmdo gravity`: the gravitational acceleration (point mass + J2, or
//! point mass alone; no centrifugal term) at a geodetic point, in ECEF and
//! local NED components.

use lvmdo_environment::earth::{Geodetic, geodetic_to_ecef, ned_basis};
use lvmdo_environment::gravity::{GravityModel, J2Gravity, PointMass};
use serde::Serialize;

use super::{CliResult, finite, input_error, print_json};

/// Options of `lvmdo gravity`.
#[derive(clap::Args)]
pub struct Args {
    /// Geodetic latitude, deg (−90 to 90). Default: Vandenberg SLC-8.
    #[arg(long = "lat-deg", default_value_t = 34.58, allow_negative_numbers = true)]
    pub lat_deg: f64,
    /// Longitude, deg, positive east (−180 to 360). Default: Vandenberg SLC-8.
    #[arg(long = "lon-deg", default_value_t = -120.63, allow_negative_numbers = true)]
    pub lon_deg: f64,
    /// Height above the WGS-84 ellipsoid, km (−100 to 1 000 000).
    #[arg(long = "alt-km", default_value_t = 0.0, allow_negative_numbers = true)]
    pub alt_km: f64,
    /// Point-mass gravity only (default: point mass + J2).
    #[arg(long)]
    pub point_mass: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The output, its fields the JSON keys (the Python bindings return the
/// same keys).
#[derive(Serialize, Debug, Clone, Copy, PartialEq)]
pub struct Output {
    /// Geodetic latitude, deg.
    pub latitude_deg: f64,
    /// Longitude, deg, positive east.
    pub longitude_deg: f64,
    /// Height above the WGS-84 ellipsoid, m.
    pub altitude_m: f64,
    /// `point mass + J2` or `point mass`.
    pub model: &'static str,
    /// The point in ECEF, m.
    pub position_ecef_m: [f64; 3],
    /// The acceleration in ECEF, m/s².
    pub ecef_m_s2: [f64; 3],
    /// The acceleration in local north-east-down components, m/s².
    pub ned_m_s2: [f64; 3],
    /// Its magnitude, m/s².
    pub magnitude_m_s2: f64,
}

impl Output {
    /// The gravitational acceleration at a geodetic point (degrees and m;
    /// the caller checks the ranges), point mass + J2 or point mass alone.
    pub fn at(lat_deg: f64, lon_deg: f64, altitude_m: f64, point_mass: bool) -> Output {
        let site = Geodetic::from_degrees(lat_deg, lon_deg, altitude_m);
        let r = geodetic_to_ecef(&site);
        let g = if point_mass {
            PointMass::default().acceleration(&r)
        } else {
            J2Gravity::default().acceleration(&r)
        };
        let ned = ned_basis(site.latitude_rad, site.longitude_rad) * g;
        Output {
            latitude_deg: lat_deg,
            longitude_deg: lon_deg,
            altitude_m: site.altitude_m,
            model: model_name(point_mass),
            position_ecef_m: [r.x, r.y, r.z],
            ecef_m_s2: [g.x, g.y, g.z],
            ned_m_s2: [ned.x, ned.y, ned.z],
            magnitude_m_s2: g.norm(),
        }
    }
}

/// The name of the model, as the output's `model` says it.
pub fn model_name(point_mass: bool) -> &'static str {
    if point_mass {
        "point mass"
    } else {
        "point mass + J2"
    }
}

/// The ranges the command takes: latitude and longitude (deg), height (km).
pub const LATITUDE_DEG: (f64, f64) = (-90.0, 90.0);
/// Longitude range, deg.
pub const LONGITUDE_DEG: (f64, f64) = (-180.0, 360.0);
/// Height range, km.
pub const ALTITUDE_KM: (f64, f64) = (-100.0, 1.0e6);

fn check(option: &str, value: f64, min: f64, max: f64) -> Result<f64, super::CliError> {
    let v = finite(option, value)?;
    if (min..=max).contains(&v) {
        Ok(v)
    } else {
        Err(input_error(format!("{option} = {v} is outside [{min}, {max}]")))
    }
}

/// Run `lvmdo gravity`.
pub fn run(args: Args) -> CliResult {
    let lat = check("--lat-deg", args.lat_deg, LATITUDE_DEG.0, LATITUDE_DEG.1)?;
    let lon = check("--lon-deg", args.lon_deg, LONGITUDE_DEG.0, LONGITUDE_DEG.1)?;
    let alt_km = check("--alt-km", args.alt_km, ALTITUDE_KM.0, ALTITUDE_KM.1)?;
    let out = Output::at(lat, lon, alt_km * 1000.0, args.point_mass);
    let (g, ned, model) = (out.ecef_m_s2, out.ned_m_s2, out.model);
    if args.json {
        return print_json(&out);
    }
    println!("Gravitational acceleration ({model}, WGS-84/EGM2008 constants, no centrifugal term)");
    println!("at latitude {lat}°, longitude {lon}°, {alt_km} km above the WGS-84 ellipsoid");
    println!();
    println!("| frame | x / north, m/s² | y / east, m/s² | z / down, m/s² |");
    println!("|---|---:|---:|---:|");
    println!("| ECEF | {:.9} | {:.9} | {:.9} |", g[0], g[1], g[2]);
    println!("| NED | {:.9} | {:.9} | {:.9} |", ned[0], ned[1], ned[2]);
    println!();
    println!("|g| = {:.9} m/s²", out.magnitude_m_s2);
    Ok(())
}
