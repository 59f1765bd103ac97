//! Every Real variable the bridge declares reads back through `get_real` as the field its name says
//! (the names of the variable table, not the value-reference arithmetic of the lookup).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use bridge::model::Parameters;
use bridge::Bridge;
use fmi2_export::variables::VarType;
use fmi2_export::{Environment, Unit};

/// The 0-based index in `name[k].…` and the rest after the bracket.
fn element(name: &str, array: &str) -> Option<(usize, String)> {
    let rest = name.strip_prefix(array)?.strip_prefix('[')?;
    let (k, tail) = rest.split_once(']')?;
    Some((
        k.parse::<usize>().ok()? - 1,
        tail.trim_start_matches('.').to_string(),
    ))
}

#[test]
fn every_real_variable_reads_the_field_its_name_names() {
    let mut b = Bridge::with_params(Parameters {
        n_spans: 3,
        ..Parameters::default()
    });
    b.init(&Environment::default()).unwrap();
    // Distinct values in every input and output field.
    let o = &mut b.outputs;
    for (k, d) in o.d.iter_mut().enumerate() {
        *d = [1e3 + k as f64, 2e3 + k as f64, 3e3 + k as f64];
    }
    for (k, v) in o.v.iter_mut().enumerate() {
        *v = [4e3 + k as f64, 5e3 + k as f64, 6e3 + k as f64];
    }
    for (k, s) in o.slope.iter_mut().enumerate() {
        *s = [7e3 + k as f64, 8e3 + k as f64];
    }
    for (k, a) in o.a.iter_mut().enumerate() {
        *a = [9e3 + k as f64, 10e3 + k as f64, 11e3 + k as f64];
    }
    for (s, m) in o.mid.iter_mut().enumerate() {
        *m = [12e3 + s as f64, 13e3 + s as f64, 14e3 + s as f64, 15e3 + s as f64];
    }
    let i = &mut b.inputs;
    for k in 0..i.x.len() {
        (i.x[k], i.fy[k], i.fz[k], i.mx[k]) =
            (16e3 + k as f64, 17e3 + k as f64, 18e3 + k as f64, 19e3 + k as f64);
    }
    let (i, o) = (&b.inputs, &b.outputs);
    let mut arrays = 0;
    for v in Bridge::model_info().variables {
        if v.var_type != VarType::Real {
            continue;
        }
        let got = b.get_real(v.vr).unwrap_or_else(|e| panic!("{}: {e}", v.name));
        let expected = if let Some((k, q)) = element(&v.name, "load") {
            match q.as_str() {
                "x" => i.x[k],
                "Fy" => i.fy[k],
                "Fz" => i.fz[k],
                "Mx" => i.mx[k],
                "dy" => o.d[k][0],
                "dz" => o.d[k][1],
                "rx" => o.d[k][2],
                "vy" => o.v[k][0],
                "vz" => o.v[k][1],
                "wx" => o.v[k][2],
                "sy" => o.slope[k][0],
                "sz" => o.slope[k][1],
                "ay" => o.a[k][0],
                "az" => o.a[k][1],
                "ax" => o.a[k][2],
                other => panic!("unexpected load variable {other}"),
            }
        } else if let Some((s, q)) = element(&v.name, "span") {
            let m = o.mid.get(s).copied().unwrap_or([0.0; 4]);
            match q.as_str() {
                "mid.dy" => m[0],
                "mid.dz" => m[1],
                "mid.ay" => m[2],
                "mid.az" => m[3],
                other => panic!("unexpected span variable {other}"),
            }
        } else {
            continue;
        };
        assert_eq!(got, expected, "{}", v.name);
        arrays += 1;
    }
    assert_eq!(arrays, 64 * 15 + 20 * 4);
}
