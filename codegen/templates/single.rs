{%- import "macros.rs" as m -%}
{% for line in view.banner %}//! {{ line }}
{% endfor -%}
{% for line in view.doc %}//! {{ line }}
{% endfor %}
{{ view.math }}
{% for f in view.functions -%}
{% call m::function(f) %}{% endcall %}
{% endfor %}
/// Every function of this module, callable by name ([`crate::Function`]): f64 in, each value
/// rounded once to f32, the f32 result widened exactly to f64.
pub const FUNCTIONS: [crate::Function; {{ view.flat.len() }}] = [
{%- for f in view.flat %}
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
];
