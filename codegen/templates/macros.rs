{#- Shared macros of the Rust templates. -#}
{% macro function(f) -%}
{% for line in f.doc %}/// {{ line }}
{% endfor -%}
#[inline]
#[must_use]
pub fn {{ f.name }}({% for p in f.params %}{{ p.name }}: {{ p.ty }}, {% endfor %}) -> {{ f.ret_ty }} {
{% for u in f.unused %}    let _ = {{ u }};
{% endfor -%}
{% for d in f.decls %}    {{ d }}
{% endfor -%}
{% for s in f.stmts %}    {{ s.lhs }} = {{ s.expr }};
{% endfor %}    {{ f.ret }}
}
{%- endmacro %}

{% macro arm_impl(a) -%}
{% if !a.design.is_empty() -%}
/// The controller design of the arm file, as the laws take it at run time.
pub const DESIGN: crate::{{ a.design_type }}<{{ a.n }}> = crate::{{ a.design_type }} { {% for (field, value) in a.design %}{{ field }}: {{ value }}, {% endfor %} };

{% endif -%}
/// This arm as a type, for code generic over arms ([`crate::Arm`]).
#[derive(Debug, Clone, Copy, Default)]
pub struct {{ a.type_name }};

impl crate::Arm<{{ a.n }}> for {{ a.type_name }} {
{% for (name, ty) in a.consts %}    const {{ name }}: {{ ty }} = {{ name }};
{% endfor %}    type Params = crate::{{ a.params_type }}<{{ a.n }}>;
    const NOMINAL: crate::{{ a.params_type }}<{{ a.n }}> = crate::{{ a.params_type }} { {% for (field, value) in a.nominal %}{{ field }}: {{ value }}, {% endfor %} };
{% if !a.design.is_empty() %}    const DESIGN: crate::{{ a.design_type }}<{{ a.n }}> = DESIGN;
{% endif %}    const FUNCTIONS: &'static [crate::Function] = &FUNCTIONS;
    const TUPLE_FUNCTIONS: &'static [crate::Function] = &TUPLE_FUNCTIONS;
    #[cfg(feature = "f32")]
    const SINGLE: &'static [crate::Function] = &single::FUNCTIONS;
    #[cfg(not(feature = "f32"))]
    const SINGLE: &'static [crate::Function] = &[];

    fn weighted_error_sq(e: &[f64; {{ a.n }}], ed: &[f64; {{ a.n }}]) -> f64 {
        let x: [f64; {{ 2 * a.n }}] = core::array::from_fn(|j| if j < {{ a.n }} { e[j] } else { ed[j - {{ a.n }}] });
        W.iter().map(|row| { let wx: f64 = row.iter().zip(&x).map(|(w, x)| w * x).sum(); wx * wx }).sum()
    }

    fn performance_weight(i: usize, j: usize) -> f64 {
        W[i][j]
    }
{% for f in a.methods %}
    fn {{ f.name }}({% for p in f.params %}{{ p.name }}: {{ p.ty }}, {% endfor %}) -> {{ f.ret_ty }} {
        {{ f.name }}({% for c in f.call_args %}{{ c }}, {% endfor %})
    }
{%- endfor %}
}

/// Every function of this arm, callable by name ([`crate::Function`]).
pub const FUNCTIONS: [crate::Function; {{ a.flat.len() }}] = [
{%- call entries(a.flat) %}{% endcall %}
];

/// Every function of this arm with several outputs, callable by name ([`crate::Function`]),
/// its outputs concatenated in order.
pub const TUPLE_FUNCTIONS: [crate::Function; {{ a.tuple_flat.len() }}] = [
{%- call entries(a.tuple_flat) %}{% endcall %}
];
{%- endmacro %}


{#- The entries of a table of `crate::Function`s, one per view of `flat`. -#}
{% macro entries(flat) -%}
{%- for f in flat.iter() %}
    crate::Function {
        name: "{{ f.name }}",
        inputs: &[{% for i in f.inputs %}"{{ i }}", {% endfor %}],
        input_lens: &[{% for l in f.input_lens %}{{ l }}, {% endfor %}],
        outputs: &[{% for o in f.outputs %}"{{ o }}", {% endfor %}],
        output_len: {{ f.output_len }},
        benchmark: {{ f.benchmark }},
        call: |inputs, out| {
            let y = {{ f.call }};
            {{ f.store }}
        },
        call_rows: {{ f.call_rows }},
    },
{%- endfor %}
{%- endmacro %}
