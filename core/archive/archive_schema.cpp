#include "core/archive/archive_schema.h"

#include <array>

namespace starbench::archive {
namespace {

// Version 1: the roles, the registries, the sessions with every table of their file, the
// analyses' figures and checks, the sign-offs, the guards and the row-level security.
constexpr const char *kV1Roles = R"sql(
DO $$
BEGIN
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'starbench_bench') THEN
    CREATE ROLE starbench_bench NOLOGIN;
  END IF;
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'starbench_reviewer') THEN
    CREATE ROLE starbench_reviewer NOLOGIN;
  END IF;
  IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = 'starbench_admin') THEN
    CREATE ROLE starbench_admin NOLOGIN;
  END IF;
END
$$;

CREATE TABLE units (
    id bigserial PRIMARY KEY,
    model text NOT NULL,
    serial text NOT NULL,
    registered_at timestamptz NOT NULL DEFAULT now(),
    UNIQUE (model, serial)
);
CREATE TABLE unit_firmware (
    unit_id bigint NOT NULL REFERENCES units (id),
    firmware text NOT NULL,
    installed_on date,
    note text NOT NULL DEFAULT '',
    PRIMARY KEY (unit_id, firmware)
);
CREATE TABLE equipment_registry (
    name text NOT NULL,
    serial text NOT NULL,
    certificate text NOT NULL,
    calibration_due date NOT NULL,
    PRIMARY KEY (name, serial)
);

CREATE TABLE sessions (
    id bigserial PRIMARY KEY,
    session_uuid uuid NOT NULL UNIQUE,
    sha256 text NOT NULL CHECK (sha256 ~ '^[0-9a-f]{64}$'),
    schema_version integer NOT NULL,
    bench_role name NOT NULL DEFAULT current_user,
    archived_at timestamptz NOT NULL DEFAULT now()
);
CREATE TABLE header (
    session_id bigint NOT NULL REFERENCES sessions (id),
    id bigint NOT NULL,
    operator_name text NOT NULL, uut_model text NOT NULL, uut_serial text NOT NULL,
    uut_firmware text NOT NULL, software_version text NOT NULL, created_utc text NOT NULL,
    procedure text NOT NULL, bench_json text NOT NULL, plan_json text NOT NULL,
    run_options_json text NOT NULL,
    PRIMARY KEY (session_id)
);
CREATE INDEX header_serial ON header (uut_serial);
CREATE TABLE equipment (
    session_id bigint NOT NULL REFERENCES sessions (id),
    position bigint NOT NULL, name text NOT NULL, serial text NOT NULL, calibration_due text NOT NULL,
    PRIMARY KEY (session_id, position)
);
CREATE TABLE steps (
    session_id bigint NOT NULL REFERENCES sessions (id),
    step_index bigint NOT NULL, status text NOT NULL, attempts bigint NOT NULL, reason text NOT NULL,
    readback_rotation_deg double precision, readback_tilt_deg double precision,
    started_s double precision, finished_s double precision,
    PRIMARY KEY (session_id, step_index)
);
CREATE TABLE captures (
    session_id bigint NOT NULL REFERENCES sessions (id),
    step_index bigint NOT NULL, capture_index bigint NOT NULL, timestamp_s double precision,
    frame_sequence bigint NOT NULL, x_px double precision, y_px double precision,
    energy_adu double precision, peak_adu double precision, snr double precision, flags bigint NOT NULL,
    has_truth bigint NOT NULL, truth_star_x_px double precision, truth_star_y_px double precision,
    truth_table_rotation_deg double precision, truth_table_tilt_deg double precision,
    window_x bigint NOT NULL, window_y bigint NOT NULL, window_width bigint NOT NULL,
    window_height bigint NOT NULL, window_pixels bytea,
    readback_rotation_deg double precision, readback_tilt_deg double precision,
    PRIMARY KEY (session_id, step_index, capture_index)
);
CREATE TABLE attitudes (
    session_id bigint NOT NULL REFERENCES sessions (id),
    step_index bigint NOT NULL, sample_index bigint NOT NULL, timestamp_s double precision,
    q_w double precision, q_x double precision, q_y double precision, q_z double precision,
    star_count bigint NOT NULL, valid bigint NOT NULL, has_true_q bigint NOT NULL,
    true_q_w double precision, true_q_x double precision, true_q_y double precision, true_q_z double precision,
    readback_rotation_deg double precision, readback_tilt_deg double precision,
    PRIMARY KEY (session_id, step_index, sample_index)
);
CREATE TABLE environment (
    session_id bigint NOT NULL REFERENCES sessions (id),
    id bigint NOT NULL, step_index bigint, timestamp_s double precision, temperature_c double precision,
    relative_humidity_pct double precision, pressure_hpa double precision,
    sensor_temperature_c double precision, in_range bigint NOT NULL,
    PRIMARY KEY (session_id, id)
);
CREATE TABLE events (
    session_id bigint NOT NULL REFERENCES sessions (id),
    id bigint NOT NULL, step_index bigint, timestamp_s double precision, utc text NOT NULL,
    level text NOT NULL, text text NOT NULL,
    PRIMARY KEY (session_id, id)
);
CREATE TABLE chain (
    session_id bigint NOT NULL REFERENCES sessions (id),
    seq bigint NOT NULL, kind text NOT NULL, step_index bigint, environment_last_id bigint NOT NULL,
    events_last_id bigint NOT NULL, sha256 text NOT NULL,
    PRIMARY KEY (session_id, seq)
);
CREATE TABLE closure (
    session_id bigint NOT NULL REFERENCES sessions (id),
    id bigint NOT NULL, sha256 text NOT NULL, digest_encoding text NOT NULL, closed_utc text NOT NULL,
    PRIMARY KEY (session_id)
);
CREATE TABLE analyses (
    session_id bigint NOT NULL REFERENCES sessions (id),
    id bigint NOT NULL, procedure text NOT NULL, options_json text NOT NULL, result_json text NOT NULL,
    software_version text NOT NULL, created_utc text NOT NULL,
    archived_at timestamptz NOT NULL DEFAULT now(),
    PRIMARY KEY (session_id, id)
);
-- Every figure and check of every analysis, taken from its result JSON as it is added
-- (the trend reads these, not the JSON).
CREATE TABLE figures (
    session_id bigint NOT NULL, analysis_id bigint NOT NULL, quantity text NOT NULL,
    value_arcsec double precision, lower_arcsec double precision, upper_arcsec double precision,
    sigma_level text,
    PRIMARY KEY (session_id, analysis_id, quantity),
    FOREIGN KEY (session_id, analysis_id) REFERENCES analyses (session_id, id)
);
CREATE INDEX figures_quantity ON figures (quantity, session_id);
CREATE TABLE checks (
    session_id bigint NOT NULL, analysis_id bigint NOT NULL, quantity text NOT NULL,
    value_arcsec double precision, limit_arcsec double precision, pass boolean NOT NULL,
    PRIMARY KEY (session_id, analysis_id, quantity),
    FOREIGN KEY (session_id, analysis_id) REFERENCES analyses (session_id, id)
);
CREATE TABLE sign_offs (
    id bigserial PRIMARY KEY,
    session_id bigint NOT NULL REFERENCES sessions (id),
    signed_by name NOT NULL DEFAULT current_user CHECK (signed_by = current_user),
    signed_at timestamptz NOT NULL DEFAULT now(),
    reviewed_sha256 text NOT NULL,
    verdict text NOT NULL CHECK (verdict IN ('accepted', 'rejected')),
    note text NOT NULL DEFAULT ''
);

CREATE FUNCTION starbench_extract_figures() RETURNS trigger
LANGUAGE plpgsql SECURITY DEFINER SET search_path = public AS $$
BEGIN
  INSERT INTO figures (session_id, analysis_id, quantity, value_arcsec, lower_arcsec, upper_arcsec, sigma_level)
  SELECT NEW.session_id, NEW.id, f->>'quantity', (f->>'value_arcsec')::double precision,
         (f->'interval_arcsec'->>'lower')::double precision, (f->'interval_arcsec'->>'upper')::double precision,
         f->>'sigma_level'
  FROM jsonb_array_elements(CASE WHEN jsonb_typeof(NEW.result_json::jsonb->'figures') = 'array'
                                 THEN NEW.result_json::jsonb->'figures' ELSE '[]'::jsonb END) AS f
  WHERE f->>'quantity' IS NOT NULL
  ON CONFLICT DO NOTHING;
  INSERT INTO checks (session_id, analysis_id, quantity, value_arcsec, limit_arcsec, pass)
  SELECT NEW.session_id, NEW.id, c->>'quantity', (c->>'value_arcsec')::double precision,
         (c->>'limit_arcsec')::double precision, (c->>'pass')::boolean
  FROM jsonb_array_elements(CASE WHEN jsonb_typeof(NEW.result_json::jsonb->'checks') = 'array'
                                 THEN NEW.result_json::jsonb->'checks' ELSE '[]'::jsonb END) AS c
  WHERE c->>'quantity' IS NOT NULL AND c->>'pass' IS NOT NULL
  ON CONFLICT DO NOTHING;
  RETURN NULL;
EXCEPTION WHEN others THEN
  RETURN NULL;  -- a result that is not the result JSON adds no figures, and is still kept
END
$$;
CREATE TRIGGER analyses_figures AFTER INSERT ON analyses FOR EACH ROW EXECUTE FUNCTION starbench_extract_figures();

-- Archived data is never changed or removed, whoever asks (grants keep the roles out;
-- these keep out the owner too).
CREATE FUNCTION starbench_append_only() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  RAISE EXCEPTION 'archived data is append-only: % on % refused', TG_OP, TG_TABLE_NAME
    USING ERRCODE = 'SBA01';
END
$$;
DO $$
DECLARE t text;
BEGIN
  FOREACH t IN ARRAY ARRAY['sessions', 'header', 'equipment', 'steps', 'captures', 'attitudes',
                           'environment', 'events', 'chain', 'closure', 'analyses', 'figures',
                           'checks', 'sign_offs'] LOOP
    EXECUTE format('CREATE TRIGGER %I BEFORE UPDATE OR DELETE ON %I FOR EACH ROW '
                   'EXECUTE FUNCTION starbench_append_only()', t || '_append_only', t);
    EXECUTE format('CREATE TRIGGER %I BEFORE TRUNCATE ON %I FOR EACH STATEMENT '
                   'EXECUTE FUNCTION starbench_append_only()', t || '_no_truncate', t);
  END LOOP;
END
$$;

-- Who may do what.
REVOKE ALL ON ALL TABLES IN SCHEMA public FROM PUBLIC;
GRANT SELECT ON ALL TABLES IN SCHEMA public TO starbench_bench, starbench_reviewer, starbench_admin;
GRANT INSERT ON sessions, header, equipment, steps, captures, attitudes, environment, events, chain,
  closure, analyses TO starbench_bench;
GRANT USAGE ON SEQUENCE sessions_id_seq TO starbench_bench;
GRANT INSERT ON sign_offs TO starbench_reviewer;
GRANT USAGE ON SEQUENCE sign_offs_id_seq TO starbench_reviewer;
GRANT INSERT, UPDATE, DELETE ON units, unit_firmware, equipment_registry TO starbench_admin;
GRANT USAGE ON SEQUENCE units_id_seq TO starbench_admin;

-- A bench sees (and adds to) only its own sessions; reviewers and admins read them all.
ALTER TABLE sessions ENABLE ROW LEVEL SECURITY;
CREATE POLICY bench_own ON sessions FOR SELECT TO starbench_bench USING (bench_role = current_user);
CREATE POLICY bench_insert ON sessions FOR INSERT TO starbench_bench WITH CHECK (bench_role = current_user);
CREATE POLICY read_all ON sessions FOR SELECT TO starbench_reviewer, starbench_admin USING (true);
DO $$
DECLARE t text;
BEGIN
  FOREACH t IN ARRAY ARRAY['header', 'equipment', 'steps', 'captures', 'attitudes', 'environment',
                           'events', 'chain', 'closure', 'analyses', 'figures', 'checks', 'sign_offs'] LOOP
    EXECUTE format('ALTER TABLE %I ENABLE ROW LEVEL SECURITY', t);
    EXECUTE format('CREATE POLICY bench_own ON %I FOR SELECT TO starbench_bench '
                   'USING (session_id IN (SELECT id FROM sessions))', t);
    EXECUTE format('CREATE POLICY read_all ON %I FOR SELECT TO starbench_reviewer, starbench_admin USING (true)', t);
  END LOOP;
  FOREACH t IN ARRAY ARRAY['header', 'equipment', 'steps', 'captures', 'attitudes', 'environment',
                           'events', 'chain', 'closure', 'analyses'] LOOP
    EXECUTE format('CREATE POLICY bench_insert ON %I FOR INSERT TO starbench_bench '
                   'WITH CHECK (session_id IN (SELECT id FROM sessions))', t);
  END LOOP;
END
$$;
CREATE POLICY reviewer_insert ON sign_offs FOR INSERT TO starbench_reviewer WITH CHECK (signed_by = current_user);
)sql";

// Version 2: a session is sealed once its push has committed. A bench adds a session's
// rows only in the transaction that added the session (analyses stay appendable); sessions
// archived before this version have no push transaction recorded and are sealed as they are.
constexpr const char *kV2Sealed = R"sql(
ALTER TABLE sessions ADD COLUMN pushed_xid xid8;
ALTER TABLE sessions ALTER COLUMN pushed_xid SET DEFAULT pg_current_xact_id();
DROP POLICY bench_insert ON sessions;
CREATE POLICY bench_insert ON sessions FOR INSERT TO starbench_bench
  WITH CHECK (bench_role = current_user AND pushed_xid = pg_current_xact_id());
DO $$
DECLARE t text;
BEGIN
  FOREACH t IN ARRAY ARRAY['header', 'equipment', 'steps', 'captures', 'attitudes', 'environment',
                           'events', 'chain', 'closure'] LOOP
    EXECUTE format('DROP POLICY bench_insert ON %I', t);
    EXECUTE format('CREATE POLICY bench_insert ON %I FOR INSERT TO starbench_bench WITH CHECK '
                   '(session_id IN (SELECT id FROM sessions WHERE pushed_xid = pg_current_xact_id()))', t);
  END LOOP;
END
$$;
)sql";

const std::array<Migration, 2> kMigrations = {{
    {1, "sessions, analyses, registries, sign-offs, roles", kV1Roles},
    {2, "a session sealed once its push has committed", kV2Sealed},
}};

} // namespace

std::span<const Migration> migrations()
{
    return kMigrations;
}

int latestSchemaVersion()
{
    return kMigrations.back().version;
}

int archiveSchemaVersion(Connection &connection)
{
    const QueryResult exists = connection.exec("SELECT to_regclass('public.schema_migrations') IS NOT NULL",
                                               "looking for the schema");
    if (exists.text(0, 0) != "t")
        return 0;
    return static_cast<int>(
        connection
            .exec("SELECT coalesce(max(version), 0) FROM schema_migrations", "reading the schema version")
            .integer(0, 0));
}

int migrate(Connection &connection, int up_to_version)
{
    if (up_to_version <= 0)
        up_to_version = latestSchemaVersion();
    connection.exec(
        "CREATE TABLE IF NOT EXISTS schema_migrations (version integer PRIMARY KEY, name text NOT NULL, "
        "applied_at timestamptz NOT NULL DEFAULT now(), applied_by name NOT NULL DEFAULT current_user)",
        "creating schema_migrations");
    int applied = 0;
    for (const Migration &m : kMigrations) {
        ArchiveTransaction transaction(connection);
        // One migrating client at a time; the others then find the work done.
        connection.exec("SELECT pg_advisory_xact_lock(5395266, 1)", "waiting for other migrations");
        const int current = archiveSchemaVersion(connection);
        if (current > latestSchemaVersion())
            throw ArchiveError("archive: its schema version " + std::to_string(current) +
                               " is newer than this StarBench knows (" +
                               std::to_string(latestSchemaVersion()) + "); use a newer StarBench");
        if (current >= m.version || m.version > up_to_version)
            continue;
        connection.exec(m.sql, "migration " + std::to_string(m.version) + " (" + m.name + ")");
        connection.exec("INSERT INTO schema_migrations (version, name) VALUES ($1, $2)",
                        "recording the migration", {std::to_string(m.version), std::string(m.name)});
        connection.exec(
            "GRANT SELECT ON schema_migrations TO starbench_bench, starbench_reviewer, starbench_admin",
            "granting the schema's version");
        transaction.commit();
        ++applied;
    }
    return applied;
}

void requireCurrentSchema(Connection &connection)
{
    const int version = archiveSchemaVersion(connection);
    if (version == latestSchemaVersion())
        return;
    if (version > latestSchemaVersion())
        throw ArchiveError("archive: its schema version " + std::to_string(version) +
                           " is newer than this StarBench knows (" + std::to_string(latestSchemaVersion()) +
                           "); use a newer StarBench");
    throw ArchiveError("archive: its schema is at version " + std::to_string(version) +
                       ", this StarBench needs " + std::to_string(latestSchemaVersion()) +
                       "; the archive's owner runs `starbench archive migrate` first");
}

} // namespace starbench::archive
