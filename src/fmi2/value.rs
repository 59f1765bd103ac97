//! A typed value of one variable, as set or read through `fmi2Set*`/`fmi2Get*`.

use std::fmt;

use super::description::BaseType;

/// A value of one of the four FMI 2.0 base types (enumerations are Integer).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// `fmi2Real`.
    Real(f64),
    /// `fmi2Integer` (also enumerations).
    Integer(i32),
    /// `fmi2Boolean`.
    Boolean(bool),
    /// `fmi2String`.
    String(String),
}

impl Value {
    /// The base type of the value.
    pub fn base_type(&self) -> BaseType {
        match self {
            Value::Real(_) => BaseType::Real,
            Value::Integer(_) => BaseType::Integer,
            Value::Boolean(_) => BaseType::Boolean,
            Value::String(_) => BaseType::String,
        }
    }

    /// The value as a number for recording (Boolean 0/1; `None` for strings).
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Real(x) => Some(*x),
            Value::Integer(i) => Some(f64::from(*i)),
            Value::Boolean(b) => Some(if *b { 1.0 } else { 0.0 }),
            Value::String(_) => None,
        }
    }

    /// Parses `text` as a value of type `base` (Booleans: true/false/1/0).
    pub fn parse(base: BaseType, text: &str) -> Option<Value> {
        let t = text.trim();
        match base {
            BaseType::Real => t.parse().ok().map(Value::Real),
            BaseType::Integer => t.parse().ok().map(Value::Integer),
            BaseType::Boolean => match t {
                "true" | "1" => Some(Value::Boolean(true)),
                "false" | "0" => Some(Value::Boolean(false)),
                _ => None,
            },
            BaseType::String => Some(Value::String(text.to_string())),
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
            Value::String(s) => f.write_str(s),
        }
    }
}
