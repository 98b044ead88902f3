/** {{ a.summary }} */
class {{ a.type_name }} {
public:
    /** Number of joints. */
    static constexpr std::size_t n = {{ a.n }};
    /** n values. */
    using Vector = std::array<double, {{ a.n }}>;
    /** n x n values, row-major. */
    using Matrix = std::array<double, {{ a.n * a.n }}>;
{% for s in a.statics %}
    /** {{ s.doc }} */
{% if s.vector %}    static Vector {{ s.cpp_name }}() noexcept {
        Vector v{};
        std::memcpy(v.data(), {{ s.symbol }}, sizeof v);
        return v;
    }
{% else %}    static double {{ s.cpp_name }}() noexcept { return {{ s.symbol }}; }
{% endif %}{% endfor %}
{% for f in a.functions %}
    /** {{ f.summary }} */
    static {{ f.cpp_ret }} {{ f.name }}({% for p in f.cpp_params %}{{ p }}{% if !loop.last %}, {% endif %}{% endfor %}) noexcept {
{% for l in f.cpp_locals %}        {{ l }}
{% endfor %}        // Cannot fail: std::array storage is never null and is aligned for double.
        (void){{ f.symbol }}({% for c in f.cpp_call %}{{ c }}{% if !loop.last %}, {% endif %}{% endfor %});
{% if !f.cpp_return.is_empty() %}        return {{ f.cpp_return }};
{% endif %}    }
{% endfor %}
    /** The controller: the C struct hinfgen_{{ a.module }}_controller, initialised with the defaults. */
    class Controller {
    public:
        Controller() noexcept { (void)hinfgen_{{ a.module }}_controller_init(&c_); }

        /** The C struct, to change the design, the effort limits or the law. */
        hinfgen_{{ a.module }}_controller& raw() noexcept { return c_; }
        const hinfgen_{{ a.module }}_controller& raw() const noexcept { return c_; }

        void set_law(Law law) noexcept { c_.law = static_cast<std::int32_t>(law); }
        Law law() const noexcept { return static_cast<Law>(c_.law); }

        /** One update into tau [N m]; on a status other than Status::ok tau is unchanged. */
        [[nodiscard]] Status update(const Vector& q, const Vector& qd, const Vector& q_ref, const Vector& qd_ref,
                                    const Vector& qdd_ref, Vector& tau) const noexcept {
            return static_cast<Status>(hinfgen_{{ a.module }}_controller_update(
                &c_, q.data(), qd.data(), q_ref.data(), qd_ref.data(), qdd_ref.data(), tau.data()));
        }

    private:
        hinfgen_{{ a.module }}_controller c_{};
    };
};
