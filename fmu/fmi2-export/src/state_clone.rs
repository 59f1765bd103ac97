//! `Clone` field by field, with a `clone_from` that reuses the target's buffers: an FMU-state
//! snapshot is overwritten and restored every coupling iteration (`fmi2GetFMUstate` on an existing
//! state, `fmi2SetFMUstate`), and a derived `clone_from` would allocate the whole unit anew.

/// Implement `Clone` for the struct `$t` from its fields, every one listed (the compiler refuses a
/// missing one in `clone`); `clone_from` calls each field's `clone_from`, so `Vec`s, `String`s and
/// nested types using this macro keep their allocations.
#[macro_export]
macro_rules! clone_by_fields {
    ($t:ty { $($field:ident),+ $(,)? }) => {
        impl ::core::clone::Clone for $t {
            fn clone(&self) -> Self {
                Self { $($field: ::core::clone::Clone::clone(&self.$field)),+ }
            }
            fn clone_from(&mut self, source: &Self) {
                let Self { $($field),+ } = source;
                $(::core::clone::Clone::clone_from(&mut self.$field, $field);)+
            }
        }
    };
}

#[cfg(test)]
mod tests {
    /// A unit-like type: buffers, a nested cloned type, an optional boxed part.
    #[derive(Debug, PartialEq)]
    struct Inner {
        u: Vec<f64>,
        name: String,
    }
    crate::clone_by_fields!(Inner { u, name });

    #[derive(Debug, PartialEq)]
    struct Outer {
        t: f64,
        inner: Inner,
        model: Option<Box<Inner>>,
    }
    crate::clone_by_fields!(Outer { t, inner, model });

    fn outer(t: f64, n: usize) -> Outer {
        let inner = || Inner {
            u: (0..n).map(|i| t + i as f64).collect(),
            name: format!("state at {t}"),
        };
        Outer {
            t,
            inner: inner(),
            model: Some(Box::new(inner())),
        }
    }

    /// `clone` and `clone_from` give equal values; `clone_from` keeps the target's buffers.
    #[test]
    fn clone_from_equals_clone_and_reuses_the_buffers() {
        let source = outer(2.0, 100);
        assert_eq!(source.clone(), source);
        let mut target = outer(1.0, 100);
        let (u_at, boxed_at) = (
            target.inner.u.as_ptr(),
            target.model.as_ref().map(|m| m.u.as_ptr()),
        );
        target.clone_from(&source);
        assert_eq!(target, source);
        assert_eq!(target.inner.u.as_ptr(), u_at);
        assert_eq!(target.model.as_ref().map(|m| m.u.as_ptr()), boxed_at);
    }

    /// A target of another shape (no model, shorter buffers) becomes equal to the source.
    #[test]
    fn clone_from_a_differently_shaped_source_is_a_full_copy() {
        let source = outer(3.0, 50);
        let mut target = outer(1.0, 5);
        target.model = None;
        target.clone_from(&source);
        assert_eq!(target, source);
        let mut empty = outer(0.0, 0);
        empty.clone_from(&Outer {
            model: None,
            ..outer(4.0, 7)
        });
        assert_eq!(
            empty,
            Outer {
                model: None,
                ..outer(4.0, 7)
            }
        );
    }
}
